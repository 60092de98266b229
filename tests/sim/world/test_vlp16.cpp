// VLP-16 beam model: elevations, rings, firing timing, azimuth step, head poses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "duloc/common/angles.hpp"
#include "duloc/sim/world/vlp16.hpp"

namespace duloc::sim {
namespace {

TEST(Vlp16, ElevationsSpanMinus15ToPlus15EveryTwoDegrees) {
  std::vector<double> degrees;
  for (int laser = 0; laser < vlp16::kLasers; ++laser)
    degrees.push_back(vlp16::elevation(laser) / kRadPerDeg);
  // Firing order interleaves low and high beams.
  EXPECT_NEAR(degrees[0], -15.0, 1e-9);
  EXPECT_NEAR(degrees[1], 1.0, 1e-9);
  EXPECT_NEAR(degrees[2], -13.0, 1e-9);
  EXPECT_NEAR(degrees[15], 15.0, 1e-9);
  std::sort(degrees.begin(), degrees.end());
  for (int i = 0; i < vlp16::kLasers; ++i)
    EXPECT_NEAR(degrees[static_cast<std::size_t>(i)], -15.0 + 2.0 * i, 1e-9);
}

TEST(Vlp16, RingsNumberBeamsFromBottomToTop) {
  std::vector<int> laser_of_ring(vlp16::kLasers, -1);
  for (int laser = 0; laser < vlp16::kLasers; ++laser) {
    const int ring = vlp16::ringOf(laser);
    ASSERT_GE(ring, 0);
    ASSERT_LT(ring, vlp16::kLasers);
    EXPECT_EQ(laser_of_ring[static_cast<std::size_t>(ring)], -1)
        << "ring " << ring << " used twice";
    laser_of_ring[static_cast<std::size_t>(ring)] = laser;
  }
  for (int ring = 1; ring < vlp16::kLasers; ++ring) {
    EXPECT_GT(vlp16::elevation(laser_of_ring[static_cast<std::size_t>(ring)]),
              vlp16::elevation(laser_of_ring[static_cast<std::size_t>(ring - 1)]));
  }
  EXPECT_THROW(vlp16::ringOf(16), std::out_of_range);
  EXPECT_THROW(vlp16::elevation(-1), std::out_of_range);
}

TEST(Vlp16, FiringTimingAndAzimuthStepAt10Hz) {
  EXPECT_NEAR(vlp16::laserOffset(15), 15 * 2.304e-6, 1e-15);
  EXPECT_NEAR(vlp16::fireTime(3, 10), 10 * 55.296e-6 + 3 * 2.304e-6, 1e-15);
  const double step_deg = vlp16::azimuthAt(vlp16::kFiringCycle, 10.0) / kRadPerDeg;
  EXPECT_NEAR(step_deg, 0.2, 0.002);
  const int firings = vlp16::firingsPerSweep(10.0);
  EXPECT_EQ(firings, 1808);
  // Every laser of the last firing fires inside the sweep, and one more firing would not.
  EXPECT_LT(vlp16::fireTime(15, firings - 1), 0.1);
  EXPECT_GE(vlp16::fireTime(15, firings), 0.1);
  EXPECT_NEAR(vlp16::azimuthAt(0.1, 10.0), 2.0 * M_PI, 1e-12);
  EXPECT_EQ(vlp16::firingsPerSweep(20.0), 904);
  EXPECT_THROW(vlp16::firingsPerSweep(0.0), std::invalid_argument);
}

TEST(Vlp16, DirectionTurnsClockwiseSeenFromAbove) {
  const Eigen::Vector3d ahead = vlp16::directionInHead(0.0, 0.0);
  const Eigen::Vector3d quarter = vlp16::directionInHead(0.0, M_PI / 2.0);
  EXPECT_TRUE(ahead.isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(quarter.isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
  const Eigen::Vector3d up = vlp16::directionInHead(15.0 * kRadPerDeg, 0.3);
  EXPECT_NEAR(up.norm(), 1.0, 1e-12);
  EXPECT_NEAR(std::asin(up.z()), 15.0 * kRadPerDeg, 1e-12);
}

TEST(Vlp16, HeadPosesAndBeamDirectionsFollowTheRig) {
  const VehicleRig rig;
  for (int head = 0; head < 2; ++head) {
    const Eigen::Isometry3d T = vlp16::T_lidar_head(rig, head);
    const Eigen::Isometry3d& mount = rig.heads[static_cast<std::size_t>(head)].T_lidar_head;
    EXPECT_TRUE(T.isApprox(mount));
    const double yaw = std::atan2(mount.linear()(1, 0), mount.linear()(0, 0));
    // Firing 0 of the lowest beam points along the head's azimuth zero, i.e. the mount yaw.
    const Eigen::Vector3d d0 = vlp16::beamDirectionInLidar(rig, head, 0, 0, 10.0);
    EXPECT_NEAR(d0.norm(), 1.0, 1e-12);
    EXPECT_NEAR(std::atan2(d0.y(), d0.x()), yaw, 1e-9);
    EXPECT_NEAR(std::asin(d0.z()), -15.0 * kRadPerDeg, 1e-12);
    // A quarter sweep later the head has turned 90 degrees clockwise.
    const int quarter = 452;  // 452 firings = 24.99 ms
    const Eigen::Vector3d dq = vlp16::beamDirectionInLidar(rig, head, 0, quarter, 10.0);
    const double turned = std::remainder(yaw - std::atan2(dq.y(), dq.x()), 2.0 * M_PI);
    EXPECT_NEAR(turned, vlp16::azimuthAt(vlp16::fireTime(0, quarter), 10.0), 1e-9);
    EXPECT_NEAR(turned, M_PI / 2.0, 0.01);
  }
  EXPECT_THROW(vlp16::T_lidar_head(rig, 2), std::out_of_range);
}

TEST(Vlp16, TheDrawingMountsAreTranslationAndYaw) {
  const VehicleRig rig;
  const Eigen::Isometry3d& front = rig.heads[0].T_lidar_head;
  EXPECT_TRUE(front.translation().isApprox(Eigen::Vector3d(7.2, 1.3, 1.05)));
  EXPECT_TRUE(front.linear().isApprox(
      Eigen::AngleAxisd(M_PI / 4.0, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
}

TEST(Vlp16, ATiltedMountTiltsTheBeams) {
  VehicleRig rig;
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY()).toRotationMatrix();
  rig.heads[0].T_lidar_head.linear() = rig.heads[0].T_lidar_head.linear() * tilt;
  const Eigen::Vector3d expected =
      rig.heads[0].T_lidar_head.linear() *
      vlp16::directionInHead(vlp16::elevation(3), vlp16::azimuthAt(vlp16::fireTime(3, 100), 10.0));
  EXPECT_TRUE(vlp16::beamDirectionInLidar(rig, 0, 3, 100, 10.0).isApprox(expected, 1e-12));
}

}  // namespace
}  // namespace duloc::sim
