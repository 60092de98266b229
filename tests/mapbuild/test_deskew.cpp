// Motion compensation: a straight wall scanned from a fast, turning vehicle comes out straight,
// head origins follow the ring, and points without a pose are dropped and counted.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/mapbuild/deskew.hpp"

namespace duloc::mapbuild {
namespace {

constexpr StampNs kStart = 1'000'000'000'000LL;

/// T_map_imu of a vehicle driving a circle: 10 m/s, yaw rate 0.5 rad/s.
Eigen::Isometry3d vehicleAt(double t) {
  const double v = 10.0;
  const double w = 0.5;
  const double yaw = w * t;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(v / w * std::sin(yaw), v / w * (1.0 - std::cos(yaw)), 1.2);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

Trajectory circleTrajectory(double duration_s, double step_s) {
  std::vector<StampedPose> poses;
  for (double t = 0.0; t <= duration_s + 1e-9; t += step_s) {
    poses.push_back(StampedPose::fromTransform(kStart + fromSeconds(t), vehicleAt(t)));
  }
  return Trajectory(std::move(poses));
}

Eigen::Isometry3d lidarImuExtrinsic() {
  Eigen::Isometry3d T_lidar_imu = Eigen::Isometry3d::Identity();
  T_lidar_imu.translation() = Eigen::Vector3d(0.6, -0.2, -0.35);
  T_lidar_imu.linear() = Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return T_lidar_imu;
}

/// A wall x = 12 in `map`, sampled while the vehicle moves: each point in the lidar frame of
/// its own time, as the sensor measures it.
LidarSweep scanWall(const Eigen::Isometry3d& T_imu_lidar, int points) {
  LidarSweep sweep;
  sweep.stamp = kStart + fromSeconds(0.2);
  for (int i = 0; i < points; ++i) {
    const double time = 0.1 * i / points;
    const Eigen::Vector3d p_map(12.0, -4.0 + 8.0 * i / points + 2.0 * time * 10.0,
                                0.5 + 2.0 * ((i * 7) % 11) / 11.0);
    const Eigen::Isometry3d T_map_lidar = vehicleAt(0.2 + time) * T_imu_lidar;
    const Eigen::Vector3f p_lidar = (T_map_lidar.inverse() * p_map).cast<float>();
    LidarPoint point;
    point.x = p_lidar.x();
    point.y = p_lidar.y();
    point.z = p_lidar.z();
    point.time = static_cast<float>(time);
    point.ring = static_cast<std::uint16_t>(i % 32);
    sweep.points.push_back(point);
  }
  return sweep;
}

TEST(Deskew, RestoresAStraightWallFromAMovingPose) {
  const Eigen::Isometry3d T_imu_lidar = lidarImuExtrinsic().inverse();
  const Trajectory T_map_imu = circleTrajectory(1.0, 0.02);  // 50 Hz, as the ground truth
  const LidarSweep sweep = scanWall(T_imu_lidar, 2000);
  DeskewParams params;
  params.min_range_m = 0.0;
  const DeskewedSweep deskewed = deskewSweep(sweep, T_map_imu, T_imu_lidar, params);
  ASSERT_EQ(deskewed.size(), sweep.points.size());
  double worst = 0.0;
  for (const Eigen::Vector3f& p : deskewed.p_map) worst = std::max(worst, std::abs(p.x() - 12.0));
  EXPECT_LT(worst, 0.002) << "the wall should be straight to the interpolation error";

  // Without motion compensation (every point at the sweep stamp) the same wall is smeared by
  // the 1 m the vehicle drives and the 2.9 deg it turns within the sweep.
  LidarSweep frozen = sweep;
  for (LidarPoint& point : frozen.points) point.time = 0.0F;
  const DeskewedSweep smeared = deskewSweep(frozen, T_map_imu, T_imu_lidar, params);
  double smeared_worst = 0.0;
  for (const Eigen::Vector3f& p : smeared.p_map)
    smeared_worst = std::max(smeared_worst, std::abs(p.x() - 12.0));
  EXPECT_GT(smeared_worst, 0.5);
}

TEST(Deskew, OriginsAreTheHeadOfEachRingAtThePointsTime) {
  const Eigen::Isometry3d T_imu_lidar = lidarImuExtrinsic().inverse();
  const Trajectory T_map_imu = circleTrajectory(1.0, 0.01);
  LidarSweep sweep = scanWall(T_imu_lidar, 64);
  DeskewParams params;
  params.min_range_m = 0.0;
  params.sensors.p_lidar_head = {Eigen::Vector3d(7.2, 1.3, 1.05),
                                 Eigen::Vector3d(-7.2, -1.3, 1.05)};
  const DeskewedSweep deskewed = deskewSweep(sweep, T_map_imu, T_imu_lidar, params);
  ASSERT_EQ(deskewed.size(), sweep.points.size());
  for (std::size_t i = 0; i < deskewed.size(); ++i) {
    const LidarPoint& point = sweep.points[deskewed.source_index[i]];
    const Eigen::Isometry3d T_map_lidar =
        vehicleAt(0.2 + static_cast<double>(point.time)) * T_imu_lidar;
    const Eigen::Vector3d head = params.sensors.p_lidar_head[point.ring / 16];
    EXPECT_LT((deskewed.origin_map[i].cast<double>() - T_map_lidar * head).norm(), 1e-3)
        << "point " << i;
  }
}

TEST(Deskew, DropsPointsWithoutPoseOrTooCloseAndKeepsTheirIndices) {
  const Eigen::Isometry3d T_imu_lidar = Eigen::Isometry3d::Identity();
  const Trajectory T_map_imu = circleTrajectory(0.25, 0.02);  // ends at 0.24 s: inside the sweep
  LidarSweep sweep;
  sweep.stamp = kStart + fromSeconds(0.2);
  for (int i = 0; i < 10; ++i) {
    LidarPoint point;
    point.x = i == 3 ? 0.1F : 5.0F;  // point 3 is a self-return next to the head
    point.time = 0.01F * static_cast<float>(i);
    sweep.points.push_back(point);
  }
  DeskewParams params;
  params.min_range_m = 0.5;
  const DeskewedSweep deskewed = deskewSweep(sweep, T_map_imu, T_imu_lidar, params);
  EXPECT_EQ(deskewed.dropped_too_close, 1u);
  EXPECT_EQ(deskewed.dropped_no_pose, 5u);  // times 0.05 .. 0.09 s are after the last pose
  ASSERT_EQ(deskewed.size(), 4u);
  EXPECT_EQ(deskewed.source_index, (std::vector<std::uint32_t>{0, 1, 2, 4}));
}

TEST(Deskew, AppliesTheCorrectionToPointsAndOrigins) {
  const Trajectory T_map_imu = circleTrajectory(1.0, 0.02);
  const LidarSweep sweep = scanWall(Eigen::Isometry3d::Identity(), 50);
  DeskewParams params;
  params.min_range_m = 0.0;
  Eigen::Isometry3d T_correction = Eigen::Isometry3d::Identity();
  T_correction.translation() = Eigen::Vector3d(0.1, -0.2, 0.05);
  T_correction.linear() = Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const DeskewedSweep plain = deskewSweep(sweep, T_map_imu, Eigen::Isometry3d::Identity(), params);
  const DeskewedSweep corrected =
      deskewSweep(sweep, T_map_imu, Eigen::Isometry3d::Identity(), params, T_correction);
  ASSERT_EQ(plain.size(), corrected.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    EXPECT_LT(
        (corrected.p_map[i].cast<double>() - T_correction * plain.p_map[i].cast<double>()).norm(),
        1e-4);
    EXPECT_LT(
        (corrected.origin_map[i].cast<double>() - T_correction * plain.origin_map[i].cast<double>())
            .norm(),
        1e-4);
  }
}

}  // namespace
}  // namespace duloc::mapbuild
