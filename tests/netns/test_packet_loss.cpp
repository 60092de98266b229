// 10 % of the packets dropped in each direction on the vehicle's link, from the start: the
// agent's tile client and a duloc-tilefetch beside it get their tiles intact (every byte hashed
// against the manifest), and the monitor receives at least 85 % of the agent's poses and sees the
// vehicle online at least 85 % of the time it drives.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <thread>

#include "fleet_in_namespaces.hpp"

namespace duloc::netns_testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr int kLossPercent = 10;
constexpr double kMinShare = 0.85;

class PacketLoss : public FleetInNamespaces {};

nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in, nullptr, false);
}

TEST_F(PacketLoss, TenPercentEachWayTilesArriveIntactAndAtLeast85PercentOfThePosesArrive) {
  lab().setFault("vehicle", {kLossPercent});
  startMapServer();
  const int port = startMonitor();
  ASSERT_GT(port, 0) << monitor_->errors();
  auto& agent = startAgent("IGV01", yard() / "d" / "IGV01");
  auto& fetch = spawn("vehicle", "tilefetch",
                      {program("duloc-tilefetch"), "--client-id", "IGV09", "--tiles", "all",
                       "--timeout", "60", "--log-level", "info"});

  // The monitor's view twice a second while the agent drives: online or not.
  int polls = 0;
  int online = 0;
  const bool first = waitUntil([&] { return vehicle(port, "IGV01").value("online", false); },
                               seconds(60), milliseconds(100));
  ASSERT_TRUE(first) << agent.errors() << monitor_->errors();
  while (agent.running()) {
    ++polls;
    online += vehicle(port, "IGV01").value("online", false) ? 1 : 0;
    std::this_thread::sleep_for(milliseconds(500));
  }
  ASSERT_EQ(agent.waitForExit(1.0), 0) << agent.errors();

  ASSERT_EQ(fetch.waitForExit(120.0), 0) << fetch.errors();
  const auto report = nlohmann::json::parse(fetch.output());
  EXPECT_TRUE(report.at("all_intact").get<bool>()) << report.dump();
  EXPECT_EQ(report.at("tiles").size(), 30u);
  EXPECT_EQ(report.at("stats").at("hash_mismatches"), 0);
  EXPECT_EQ(report.at("stats").at("decode_failures"), 0);

  const auto stats = readJson(dir() / "IGV01.json");
  ASSERT_TRUE(stats.is_object()) << agent.errors();
  EXPECT_GT(stats.at("tiles_loaded").get<int>(), 0) << "the agent's own tiles came over the loss";
  const auto published = stats.at("poses_published").get<std::int64_t>();
  ASSERT_GT(published, 200);
  // What is still in flight to the monitor lands within a heartbeat or two.
  std::int64_t received = -1;
  waitUntil(
      [&] {
        const auto now = vehicle(port, "IGV01").value("poses", std::int64_t{0});
        const bool settled = now == received;
        received = now;
        return settled;
      },
      seconds(5), milliseconds(500));
  const double pose_share = static_cast<double>(received) / static_cast<double>(published);
  const double online_share = static_cast<double>(online) / std::max(1, polls);
  const auto link = lab().counters("vehicle");
  const double in_loss =
      static_cast<double>(link.in_dropped) / static_cast<double>(link.in_packets);
  const double out_loss =
      static_cast<double>(link.out_dropped) / static_cast<double>(link.out_packets);
  EXPECT_NEAR(in_loss, kLossPercent / 100.0, 0.02);
  EXPECT_NEAR(out_loss, kLossPercent / 100.0, 0.02);
  EXPECT_GE(pose_share, kMinShare) << received << " of " << published;
  EXPECT_GE(online_share, kMinShare) << online << " of " << polls << " polls";
  std::cout << "[ figures  ] " << kLossPercent << " % loss each way (measured in "
            << 100.0 * in_loss << " %, out " << 100.0 * out_loss << " %): monitor received "
            << received << " of " << published << " poses (" << 100.0 * pose_share
            << " %), vehicle online in " << online << " of " << polls << " polls ("
            << 100.0 * online_share << " %); tilefetch 30 tiles intact, "
            << report.at("stats").at("retries") << " retries, " << report.at("elapsed_ms")
            << " ms\n";
}

}  // namespace
}  // namespace duloc::netns_testing
