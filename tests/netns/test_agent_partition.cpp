// An agent cut off from the map server and the monitor for 30 s (every packet on its link
// dropped): it keeps localizing on the tiles it holds, its trajectory has no gap through the cut
// and stays on the ground truth; nothing of it reaches the monitor, which raises OFFLINE; when
// the link is back the agent's poses arrive again and the monitor clears OFFLINE.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <thread>

#include "duloc/common/tum.hpp"
#include "fleet_in_namespaces.hpp"

namespace duloc::netns_testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;

constexpr auto kCut = seconds(30);

class AgentPartition : public FleetInNamespaces {
 protected:
  std::int64_t posesAtMonitor(int port) const {
    return vehicle(port, "IGV01").value("poses", std::int64_t{-1});
  }
  bool offline(int port) const { return !alerts(port, "OFFLINE/IGV01", "active").empty(); }
  /// The OFFLINE alert of IGV01 cleared after being raised at or after `since_ms`.
  nlohmann::json clearedOffline(int port, std::int64_t since_ms) const {
    for (const auto& a : alerts(port, "OFFLINE/IGV01", "recent_cleared")) {
      if (a["raised_ms"].get<std::int64_t>() >= since_ms) return a;
    }
    return nlohmann::json::object();
  }
};

/// [ms] since the epoch on the clock the monitor stamps its alerts with.
std::int64_t wallMs() {
  return std::chrono::duration_cast<milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

/// [s] the largest gap between consecutive poses.
double largestGapS(const Trajectory& trajectory) {
  double gap = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    gap = std::max(gap, toSeconds(trajectory.poses()[i].stamp - trajectory.poses()[i - 1].stamp));
  }
  return gap;
}

/// [m] the largest horizontal distance of an estimated pose from the truth at its stamp.
double largestErrorM(const Trajectory& estimate, const Trajectory& truth) {
  double error = 0.0;
  for (const auto& pose : estimate.poses()) {
    const auto true_pose = truth.interpolate(pose.stamp, fromSeconds(0.1));
    if (!true_pose) continue;
    error = std::max(error, (pose.position - true_pose->position).head<2>().norm());
  }
  return error;
}

TEST_F(AgentPartition, CutOffFor30sItKeepsLocalizingAndTheMonitorRaisesOfflineThenClearsIt) {
  auto& server = startMapServer();
  const int port = startMonitor();
  ASSERT_GT(port, 0) << monitor_->errors() << server.errors();
  auto& agent = startAgent("IGV01", drive() / "d" / "IGV01");
  ASSERT_TRUE(waitUntil([&] { return posesAtMonitor(port) >= 40; }, seconds(60)))
      << "the agent never reached the monitor\n"
      << agent.errors() << monitor_->errors();
  // Online before the cut (a loaded host may delay the first poses past the 1 s limit).
  ASSERT_TRUE(waitUntil([&] { return !offline(port); }, seconds(10))) << monitor_->errors();

  const std::int64_t cut_ms = wallMs();
  lab().setFault("vehicle", {100});
  const auto cut_at = Clock::now();
  ASSERT_TRUE(waitUntil([&] { return offline(port); }, seconds(10))) << monitor_->errors();
  const std::int64_t at_raise = posesAtMonitor(port);
  std::this_thread::sleep_until(cut_at + kCut);  // the cut lasts this long: nothing to await
  ASSERT_TRUE(agent.running()) << agent.errors();
  EXPECT_EQ(posesAtMonitor(port), at_raise) << "a pose crossed the cut link";
  const auto cut = lab().counters("vehicle");
  EXPECT_EQ(cut.in_dropped, cut.in_packets);
  EXPECT_EQ(cut.out_dropped, cut.out_packets);
  EXPECT_GT(cut.out_dropped, 600u) << "the agent kept publishing (20 Hz poses, 1 Hz health)";
  EXPECT_TRUE(offline(port)) << "OFFLINE holds through the cut";

  const std::int64_t restore_ms = wallMs();
  lab().setFault("vehicle", {});
  ASSERT_TRUE(waitUntil([&] { return !offline(port); }, seconds(20)))
      << monitor_->errors() << agent.errors();
  EXPECT_TRUE(waitUntil([&] { return posesAtMonitor(port) >= at_raise + 40; }, seconds(10)))
      << "poses arrive again after the reconnect";
  const auto cleared = clearedOffline(port, cut_ms);
  ASSERT_FALSE(cleared.empty()) << monitor_->errors();
  const double raised_after_s =
      1e-3 * static_cast<double>(cleared["raised_ms"].get<std::int64_t>() - cut_ms);
  const double cleared_after_s =
      1e-3 * static_cast<double>(cleared["cleared_ms"].get<std::int64_t>() - restore_ms);
  EXPECT_GE(raised_after_s, 0.9) << "the monitor's 1 s limit, less the last pose's age at the cut";
  // The only vehicle: when it goes silent the whole fleet does, so OFFLINE waits the fleet hold
  // (offline after_s 1 s + fleet_hold_s 2 s), plus the monitor's tick and the last pose's age.
  EXPECT_LE(raised_after_s, 3.5);
  EXPECT_GE(cleared_after_s, 0.0);
  EXPECT_LE(cleared_after_s, 5.0);

  ASSERT_EQ(agent.waitForExit(90.0), 0) << agent.errors();
  const Trajectory estimate = readTum((dir() / "IGV01.tum").string());
  const Trajectory truth = readTum((drive() / "d" / "IGV01" / "ground_truth.tum").string());
  ASSERT_GT(estimate.size(), 100u);
  const double span_s = toSeconds(estimate.endStamp() - estimate.startStamp());
  EXPECT_GT(span_s, std::chrono::duration<double>(kCut).count() + 10.0)
      << "the trajectory spans the cut with time on both sides";
  EXPECT_LT(largestGapS(estimate), 0.05) << "100 Hz poses throughout, the cut included";
  EXPECT_LT(largestErrorM(estimate, truth), 0.5) << "localized on the held tiles";
  std::cout << "[ figures  ] OFFLINE raised " << raised_after_s << " s after the cut, cleared "
            << cleared_after_s << " s after the reconnect; trajectory " << span_s
            << " s, largest gap " << largestGapS(estimate) << " s, largest horizontal error "
            << largestErrorM(estimate, truth) << " m\n";
}

}  // namespace
}  // namespace duloc::netns_testing
