// What the reporter publishes: every 5th pose, health once per second of sensor time, nothing
// after the silent-after fault.
#include <gtest/gtest.h>

#include "duloc/agent_fleet/vehicle_reporter.hpp"

namespace duloc::agent_fleet {
namespace {

struct Published {
  std::vector<msg::VehiclePose> poses;
  std::vector<nav_msgs::msg::Odometry> odometry;
  std::vector<msg::VehicleHealth> health;
  ReporterSink sink() {
    return {[this](msg::VehiclePose& p) { poses.push_back(p); },
            [this](nav_msgs::msg::Odometry& o) { odometry.push_back(o); },
            [this](msg::VehicleHealth& h) { health.push_back(h); }};
  }
};

/// 100 Hz poses and IMU arrivals over [0, seconds).
void drive(VehicleReporter& reporter, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 100.0); ++i) {
    const StampNs t = 10'000'000LL * i;
    StampedPose pose;
    pose.stamp = t;
    pose.position = Eigen::Vector3d(0.02 * i, 0.0, 0.0);
    reporter.onPose(pose, false);
    reporter.onImu(t);
    if (i % 10 == 0) reporter.onLidar(t);
  }
}

TEST(VehicleReporter, TwentyHertzPosesAndOneHertzHealth) {
  const core::Estimator estimator(core::EstimatorParams{}, nullptr);
  Published out;
  ReporterParams params;
  params.vehicle_id = "IGV03";
  VehicleReporter reporter(params, estimator, nullptr, out.sink());
  drive(reporter, 3.0);
  ASSERT_EQ(out.poses.size(), 60u);
  EXPECT_EQ(out.odometry.size(), 60u);
  EXPECT_EQ(out.poses[1].stamp_ns() - out.poses[0].stamp_ns(), 50'000'000LL);
  EXPECT_EQ(out.poses[59].seq(), 60u);
  EXPECT_EQ(out.poses[0].vehicle_id(), "IGV03");
  ASSERT_EQ(out.health.size(), 2u);  // at 1 s and 2 s after the first frame
  EXPECT_EQ(out.health[1].stamp_ns() - out.health[0].stamp_ns(), 1'000'000'000LL);
  // No start pose: the filter is not tracking yet.
  EXPECT_EQ(out.health[0].state(), msg::HEALTH_INITIALIZING);
  EXPECT_FALSE(out.health[0].reason().empty());
  EXPECT_NEAR(out.health[1].imu_rate_hz(), 100.0, 1.0);
  EXPECT_NEAR(out.health[1].lidar_rate_hz(), 10.0, 1.0);
}

TEST(VehicleReporter, SilentAfterFaultHoldsEverythingBack) {
  const core::Estimator estimator(core::EstimatorParams{}, nullptr);
  Published out;
  ReporterParams params;
  params.silent_after_s = 1.5;
  VehicleReporter reporter(params, estimator, nullptr, out.sink());
  drive(reporter, 4.0);
  ASSERT_FALSE(out.poses.empty());
  EXPECT_LE(out.poses.back().stamp_ns(), fromSeconds(1.5));
  EXPECT_EQ(out.health.size(), 1u);
  EXPECT_GT(reporter.counters().suppressed, 40u);
}

}  // namespace
}  // namespace duloc::agent_fleet
