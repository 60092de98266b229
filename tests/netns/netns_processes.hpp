// The network-fault tests' fixture: a NetnsLab of the test's own and the programs it runs in its
// hosts on the test's DDS domain, UDP only (DULOC_DDS_TRANSPORT=udp: Fast DDS's shared memory
// would otherwise be a path between namespaces that no network fault cuts). Skips the test, saying
// why, where namespaces cannot be made. TearDown ends the programs, then removes the lab.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "map_service_support.hpp"
#include "netns_lab.hpp"

namespace duloc::netns_testing {

namespace mst = map_service::testing;

class NetnsProcesses : public ::testing::Test {
 protected:
  /// The hosts of the lab; called by SetUp().
  virtual std::vector<std::string> hosts() const = 0;

  void SetUp() override;
  void TearDown() override;

  /// `argv` run inside `host`, "--domain N" appended; output in dir()/<name>.out and .err.
  process::ChildProcess& spawn(const std::string& host, const std::string& name,
                               std::vector<std::string> argv);
  /// GET `path` from the HTTP server on 127.0.0.1:`port` inside `host`; an empty object when it
  /// does not answer 200 with JSON.
  nlohmann::json getJson(const std::string& host, int port, const std::string& path) const;

  /// Polls `done` every `period` until it holds (true) or `timeout` has passed (false).
  static bool waitUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                        std::chrono::milliseconds period = std::chrono::milliseconds(200));

  NetnsLab& lab() { return *lab_; }
  const std::filesystem::path& dir() const { return dir_.path(); }

 private:
  mst::TempDir dir_{"netns"};
  std::unique_ptr<NetnsLab> lab_;
  std::unique_ptr<mst::DomainProcesses> processes_;
};

}  // namespace duloc::netns_testing
