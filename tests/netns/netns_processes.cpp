// The network-fault tests' fixture (see netns_processes.hpp).
#include "netns_processes.hpp"

#include <httplib.h>

#include <thread>

namespace duloc::netns_testing {

void NetnsProcesses::SetUp() {
  const std::string reason = NetnsLab::unavailableReason();
  if (!reason.empty()) GTEST_SKIP() << "network namespaces unavailable: " << reason;
  lab_ = std::make_unique<NetnsLab>(dir(), hosts());
  processes_ = std::make_unique<mst::DomainProcesses>(
      mst::testDomain(), dir(), std::vector<std::string>{"DULOC_DDS_TRANSPORT=udp"});
}

void NetnsProcesses::TearDown() {
  processes_.reset();  // the programs end before their namespaces go
  lab_.reset();
}

process::ChildProcess& NetnsProcesses::spawn(const std::string& host, const std::string& name,
                                             std::vector<std::string> argv) {
  return processes_->spawn(name, lab_->argv(host, std::move(argv)));
}

nlohmann::json NetnsProcesses::getJson(const std::string& host, int port,
                                       const std::string& path) const {
  nlohmann::json out = nlohmann::json::object();
  lab_->runIn(host, [&] {
    httplib::Client http("127.0.0.1", port);
    http.set_connection_timeout(2);
    http.set_read_timeout(5);
    const auto reply = http.Get(path.c_str());
    if (reply && reply->status == 200) {
      out = nlohmann::json::parse(reply->body, nullptr, false);
      if (out.is_discarded()) out = nlohmann::json::object();
    }
  });
  return out;
}

bool NetnsProcesses::waitUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                               std::chrono::milliseconds period) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(period);
  }
  return true;
}

}  // namespace duloc::netns_testing
