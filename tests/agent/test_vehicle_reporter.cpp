// What the reporter publishes: every 5th pose, health once per second of sensor time, nothing
// after the silent-after fault (and says so once); how often it checks the pose against the prior
// map.
#include <gtest/gtest.h>

#include <stdexcept>

#include "duloc/agent/vehicle_reporter.hpp"

namespace duloc::agent {
namespace {

struct Published {
  std::vector<msg::VehiclePose> poses;
  std::vector<nav_msgs::msg::Odometry> odometry;
  std::vector<msg::VehicleHealth> health;
  ReporterSink sink() {
    return {[this](msg::VehiclePose& p) { poses.push_back(p); },
            [this](nav_msgs::msg::Odometry& o) { odometry.push_back(o); },
            [this](msg::VehicleHealth& h) { health.push_back(h); },
            {}};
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
  ReporterSink sink = out.sink();
  int silenced = 0;
  StampNs last_pose_when_silenced = -1;
  sink.silenced = [&] {
    ++silenced;
    last_pose_when_silenced = out.poses.empty() ? 0 : out.poses.back().stamp_ns();
  };
  VehicleReporter reporter(params, estimator, nullptr, sink);
  drive(reporter, 4.0);
  ASSERT_FALSE(out.poses.empty());
  EXPECT_LE(out.poses.back().stamp_ns(), fromSeconds(1.5));
  EXPECT_EQ(out.health.size(), 1u);
  EXPECT_GT(reporter.counters().suppressed, 40u);
  // Told once, when it began (the agent's heartbeat stops there), after the last pose went out.
  EXPECT_EQ(silenced, 1);
  EXPECT_EQ(last_pose_when_silenced, out.poses.back().stamp_ns());
}

/// A prior map of one ground plane under the vehicle.
core::PriorMap groundMap() {
  core::PriorMap prior;
  std::vector<core::PriorPlane> planes;
  for (int x = -5; x < 5; ++x) {
    core::PriorPlane plane;
    plane.centroid = Eigen::Vector3f(static_cast<float>(x) + 0.5F, 0.5F, 0.0F);
    plane.planarity = 0.9F;
    plane.point_count = 30;
    planes.push_back(plane);
  }
  prior.setTile(0, planes);
  return prior;
}

/// Used sweeps at 10 Hz over [0, seconds); returns how many were reported.
int sweeps(VehicleReporter& reporter, double seconds) {
  int n = 0;
  for (; n < static_cast<int>(seconds * 10.0); ++n) {
    core::SweepReport report;
    report.used = true;
    report.end_stamp = 100'000'000LL * n;
    reporter.onSweep(report, 3.0, 5.0);
  }
  return n;
}

TEST(VehicleReporter, ChecksThePoseAgainstThePriorMapOncePerPeriod) {
  const core::Estimator estimator(core::EstimatorParams{}, nullptr);
  const core::PriorMap prior = groundMap();
  Published out;
  ReporterParams params;
  VehicleReporter every_fifth(params, estimator, &prior, out.sink());  // default 0.2 s
  ASSERT_EQ(sweeps(every_fifth, 4.0), 40);
  EXPECT_EQ(every_fifth.counters().map_checks, 20u);
  EXPECT_EQ(every_fifth.mapCheckMs().size(), 20u);
  params.monitor.map_check_period_s = 0.0;
  VehicleReporter every_sweep(params, estimator, &prior, out.sink());
  sweeps(every_sweep, 4.0);
  EXPECT_EQ(every_sweep.counters().map_checks, 40u);
  VehicleReporter no_map(params, estimator, nullptr, out.sink());
  sweeps(no_map, 1.0);
  EXPECT_EQ(no_map.counters().map_checks, 0u);
  params.monitor.map_check_period_s = -1.0;
  EXPECT_THROW(VehicleReporter(params, estimator, &prior, out.sink()), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::agent
