// The network-fault harness itself: two hosts reach each other over the lab's bridge, a share of
// the packets is dropped as asked and counted, a cut link carries nothing, and the namespaces go
// with the lab, also those of a test that was killed (the next lab removes them).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "duloc/common/child_process.hpp"
#include "map_service_support.hpp"
#include "netns_lab.hpp"

namespace duloc::netns_testing {
namespace {

namespace fs = std::filesystem;
namespace mst = map_service::testing;

constexpr int kDatagrams = 400;

/// Sends kDatagrams small UDP datagrams from `from` to `to`'s address (port 9: discard).
void sendDatagrams(const NetnsLab& lab, const std::string& from, const std::string& to) {
  lab.runIn(from, [&] {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in target{};
    target.sin_family = AF_INET;
    target.sin_port = htons(9);
    ASSERT_EQ(::inet_pton(AF_INET, lab.address(to).c_str(), &target.sin_addr), 1);
    const char payload[16] = "duloc-lab-probe";
    for (int i = 0; i < kDatagrams; ++i) {
      // A cut link fails some sends outright (no neighbour): those count as dropped too.
      static_cast<void>(::sendto(fd, payload, sizeof payload, 0,
                                 reinterpret_cast<const sockaddr*>(&target), sizeof target));
    }
    ::close(fd);
  });
}

bool namespaceExists(const std::string& name) { return fs::exists("/var/run/netns/" + name); }

class NetnsLabTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string reason = NetnsLab::unavailableReason();
    if (!reason.empty()) GTEST_SKIP() << "network namespaces unavailable: " << reason;
  }
  mst::TempDir dir_{"netns_lab"};
};

TEST_F(NetnsLabTest, APacketShareIsDroppedEachWayAndCounted) {
  NetnsLab lab(dir_.path(), {"a", "b"});
  lab.setFault("a", {30});
  sendDatagrams(lab, "a", "b");
  const auto a = lab.counters("a");
  const auto b = lab.counters("b");
  // Each datagram is dropped with probability 0.3: 120 expected, 4 sigma is +-37.
  EXPECT_GE(a.out_packets, static_cast<std::uint64_t>(kDatagrams));
  EXPECT_NEAR(static_cast<double>(a.out_dropped), 0.3 * kDatagrams, 37.0);
  EXPECT_EQ(b.in_packets, a.out_packets - a.out_dropped) << "b receives what a let through";
  EXPECT_EQ(b.in_dropped, 0u);
}

TEST_F(NetnsLabTest, ACutLinkCarriesNothingAndClearingTheFaultRestoresIt) {
  NetnsLab lab(dir_.path(), {"a", "b"});
  lab.setFault("b", {100});
  sendDatagrams(lab, "a", "b");
  EXPECT_EQ(lab.counters("b").in_dropped, lab.counters("b").in_packets);
  lab.setFault("b", {});
  sendDatagrams(lab, "a", "b");
  const auto b = lab.counters("b");
  EXPECT_GE(b.in_packets, static_cast<std::uint64_t>(kDatagrams));
  EXPECT_EQ(b.in_dropped, 0u);
}

TEST_F(NetnsLabTest, TheLabsNamespacesGoWithIt) {
  std::string a_ns;
  {
    NetnsLab lab(dir_.path(), {"a"});
    a_ns = lab.ns("a");
    EXPECT_TRUE(namespaceExists(a_ns));
    EXPECT_EQ(a_ns, "duloc-lab-" + std::to_string(::getpid()) + "-a");
  }
  EXPECT_FALSE(namespaceExists(a_ns));
  EXPECT_FALSE(namespaceExists("duloc-lab-" + std::to_string(::getpid()) + "-hub"));
}

TEST_F(NetnsLabTest, TheNamespacesOfAKilledTestAreRemovedByTheNextLab) {
  const fs::path ready = dir_.path() / "ready";
  process::ChildOptions options;
  options.stdout_path = (dir_.path() / "killed.out").string();
  options.die_with_parent = true;
  process::ChildProcess killed(
      "killed",
      [&] {
        NetnsLab lab(dir_.path(), {"a", "b"});
        std::ofstream(ready) << "ready\n";
        for (;;) ::pause();  // until SIGKILL: the lab's destructor never runs
        return 0;
      },
      options);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!fs::exists(ready) && killed.running() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(fs::exists(ready)) << killed.output();
  const std::string left = "duloc-lab-" + std::to_string(killed.pid()) + "-";
  ASSERT_TRUE(namespaceExists(left + "a"));
  killed.signal(SIGKILL);
  ASSERT_EQ(killed.waitForExit(10.0), 128 + SIGKILL);
  EXPECT_TRUE(namespaceExists(left + "hub")) << "left behind by the killed test";

  NetnsLab next(dir_.path(), {"c"});
  for (const char* host : {"hub", "a", "b"}) EXPECT_FALSE(namespaceExists(left + host)) << host;
  EXPECT_TRUE(namespaceExists(next.ns("c")));
}

}  // namespace
}  // namespace duloc::netns_testing
