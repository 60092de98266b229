// The offline run's per-pose health: one row per 100 Hz pose from the run's core::HealthMonitor
// (a vehicle standing in the synthetic yard).
#include <gtest/gtest.h>

#include <cmath>

#include "../core/synthetic_yard.hpp"
#include "duloc/localization/localization_run.hpp"

namespace duloc::localization {
namespace {

using core::testing::SyntheticYard;

RunOptions withHealth() {
  RunOptions options;
  options.health = core::HealthMonitorParams{};
  return options;
}

TEST(LocalizationHealth, EveryPoseHasItsHealthRow) {
  const core::PriorMap prior = SyntheticYard::priorMap();
  LocalizationRun run(withHealth(), &prior);
  SyntheticYard yard(3.0);
  run.run(yard);
  const RunSummary& summary = run.summary();
  ASSERT_GE(summary.poses.size(), 190u);  // 100 Hz from the first sweep's end (1 s) to 3 s
  ASSERT_EQ(summary.pose_health.size(), summary.poses.size());
  for (std::size_t i = 0; i < summary.poses.size(); ++i) {
    const PoseHealth& row = summary.pose_health[i];
    ASSERT_EQ(row.stamp, summary.poses[i].stamp) << "row " << i;
    EXPECT_EQ(row.state, core::HealthState::kTracking) << "row " << i;
    EXPECT_TRUE(std::isfinite(row.sigma_h_m) && row.sigma_h_m > 0.0 && row.sigma_h_m < 0.1)
        << row.sigma_h_m;
    EXPECT_TRUE(std::isfinite(row.sigma_v_m) && row.sigma_v_m > 0.0 && row.sigma_v_m < 0.1)
        << row.sigma_v_m;
  }
  ASSERT_NE(run.health(), nullptr);
  EXPECT_FALSE(run.health()->mapCheckMs().empty()) << "the run's prior map is checked";
}

TEST(LocalizationHealth, WithoutTheOptionThereIsNoMonitor) {
  const core::PriorMap prior = SyntheticYard::priorMap();
  LocalizationRun run(RunOptions{}, &prior);
  SyntheticYard yard(2.0);
  run.run(yard);
  EXPECT_FALSE(run.summary().poses.empty());
  EXPECT_TRUE(run.summary().pose_health.empty());
  EXPECT_EQ(run.health(), nullptr);
}

}  // namespace
}  // namespace duloc::localization
