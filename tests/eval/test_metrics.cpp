// Per-pose errors and their statistics on trajectories with a known error.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/eval/evaluation.hpp"
#include "duloc/eval/metrics.hpp"
#include "duloc/eval/pose_error.hpp"
#include "eval_fixtures.hpp"

namespace duloc::eval {
namespace {

using fixtures::kGtPeriodNs;
using fixtures::kStartNs;

Trajectory arcGroundTruth() {
  return fixtures::sample(fixtures::circleArc, kStartNs, kStartNs + 20 * kNsPerSecond, kGtPeriodNs);
}

/// The ground truth moved by `forward` along and `left` across its own heading.
Trajectory shiftedInHeadingFrame(const Trajectory& gt, double forward, double left) {
  return fixtures::transformed(gt, [&](const StampedPose& pose) {
    const double yaw = fixtures::yawOfPose(pose);
    StampedPose shifted = pose;
    shifted.position += forward * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0) +
                        left * Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
    return shifted;
  });
}

TEST(ErrorStats, FollowsEvoDefinitions) {
  const ErrorStats stats = computeStats({4.0, 1.0, 3.0, 2.0});
  EXPECT_DOUBLE_EQ(stats.mean, 2.5);
  EXPECT_DOUBLE_EQ(stats.rmse, std::sqrt((16.0 + 1.0 + 9.0 + 4.0) / 4.0));
  EXPECT_DOUBLE_EQ(stats.median, 2.5);
  EXPECT_DOUBLE_EQ(stats.std, std::sqrt((2.25 + 2.25 + 0.25 + 0.25) / 4.0));
  EXPECT_DOUBLE_EQ(stats.min, 1.0);
  EXPECT_DOUBLE_EQ(stats.max, 4.0);
  EXPECT_DOUBLE_EQ(computeStats({3.0, 1.0, 2.0}).median, 2.0);
  EXPECT_THROW(computeStats({}), std::invalid_argument);
}

TEST(PoseErrors, ConstantOffsetGivesItsNormAsAte) {
  const Trajectory gt = arcGroundTruth();
  const Eigen::Vector3d offset(0.3, -0.4, 0.12);
  const Trajectory est = fixtures::transformed(gt, [&](const StampedPose& pose) {
    StampedPose moved = pose;
    moved.position += offset;
    return moved;
  });
  const Metrics m = evaluate(gt, est).metrics;
  EXPECT_NEAR(m.translation_m.mean, offset.norm(), 1e-9);
  EXPECT_NEAR(m.translation_m.rmse, offset.norm(), 1e-9);
  EXPECT_NEAR(m.translation_m.max, offset.norm(), 1e-9);
  EXPECT_LT(m.yaw_abs_rad.max, 1e-12);
  // On a quarter-plus turn the fixed map offset swings between the two heading axes, but its
  // planar part is always shared between them.
  EXPECT_NEAR(m.lateral_abs_m.max, offset.head<2>().norm(), 1e-4);
  EXPECT_NEAR(m.longitudinal_abs_m.max, offset.head<2>().norm(), 1e-4);
  EXPECT_EQ(m.poses, gt.size());
}

TEST(PoseErrors, LateralOnlyError) {
  const Trajectory gt = arcGroundTruth();
  const double e = 0.15;
  const Metrics m = evaluate(gt, shiftedInHeadingFrame(gt, 0.0, -e)).metrics;
  EXPECT_NEAR(m.lateral_abs_m.mean, e, 1e-9);
  EXPECT_NEAR(m.lateral_abs_m.max, e, 1e-9);
  EXPECT_LT(m.longitudinal_abs_m.max, 1e-9);
  EXPECT_NEAR(m.translation_m.mean, e, 1e-9);
  EXPECT_LT(m.yaw_abs_rad.max, 1e-12);
}

TEST(PoseErrors, LongitudinalOnlyError) {
  const Trajectory gt = arcGroundTruth();
  const double e = 0.4;
  const Metrics m = evaluate(gt, shiftedInHeadingFrame(gt, e, 0.0)).metrics;
  EXPECT_NEAR(m.longitudinal_abs_m.mean, e, 1e-9);
  EXPECT_NEAR(m.longitudinal_abs_m.max, e, 1e-9);
  EXPECT_LT(m.lateral_abs_m.max, 1e-9);
  EXPECT_NEAR(m.translation_m.max, e, 1e-9);
}

TEST(PoseErrors, HorizontalIsTheXyNormAndVerticalTheHeightInTheMapFrame) {
  const Trajectory gt = arcGroundTruth();
  const Trajectory est = fixtures::transformed(gt, [&](const StampedPose& pose) {
    StampedPose moved = pose;
    // The height error grows along the arc, the planar one stays 0.5 m whatever the heading.
    const double t = toSeconds(pose.stamp - gt.startStamp());
    moved.position += Eigen::Vector3d(0.3, -0.4, -0.01 * t);
    return moved;
  });
  const Metrics m = evaluate(gt, est).metrics;
  const double v_max = 0.01 * toSeconds(gt.endStamp() - gt.startStamp());
  EXPECT_NEAR(m.horizontal_m.mean, 0.5, 1e-9);
  EXPECT_NEAR(m.horizontal_m.max, 0.5, 1e-9);
  EXPECT_NEAR(m.vertical_m.max, v_max, 1e-9);
  EXPECT_NEAR(m.vertical_m.mean, 0.5 * v_max, 0.01 * v_max);  // evenly spaced stamps
  EXPECT_GT(m.translation_m.max, m.horizontal_m.max);
}

TEST(PoseErrors, SignsFollowHeadingAndLeftNormal) {
  PosePair pair;
  pair.gt.orientation = fixtures::yawQuaternion(kPi / 2.0);  // heading +y, left is -x
  pair.est.position = Eigen::Vector3d(-0.2, 0.5, 0.0);
  const PoseError error = poseError(pair);
  EXPECT_NEAR(error.longitudinal_m, 0.5, 1e-12);
  EXPECT_NEAR(error.lateral_m, 0.2, 1e-12);
}

TEST(PoseErrors, YawOnlyError) {
  const Trajectory gt = arcGroundTruth();
  for (const double delta : {2.0 * kRadPerDeg, -3.5 * kRadPerDeg}) {
    const Trajectory est = fixtures::transformed(gt, [&](const StampedPose& pose) {
      StampedPose turned = pose;
      turned.orientation = pose.orientation * fixtures::yawQuaternion(delta);
      return turned;
    });
    const Metrics m = evaluate(gt, est).metrics;
    EXPECT_NEAR(m.yaw_abs_rad.mean, std::abs(delta), 1e-9);
    EXPECT_NEAR(m.yaw_abs_rad.max, std::abs(delta), 1e-9);
    EXPECT_LT(m.translation_m.max, 1e-12);
  }
}

TEST(PoseErrors, YawErrorWrapsAcrossHalfTurn) {
  PosePair pair;
  pair.gt.orientation = fixtures::yawQuaternion(179.0 * kRadPerDeg);
  pair.est.orientation = fixtures::yawQuaternion(-179.0 * kRadPerDeg);
  EXPECT_NEAR(poseError(pair).yaw_rad, 2.0 * kRadPerDeg, 1e-9);
  std::swap(pair.gt, pair.est);
  EXPECT_NEAR(poseError(pair).yaw_rad, -2.0 * kRadPerDeg, 1e-9);
}

TEST(PoseErrors, WrapAngleIsHalfOpen) {
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), -kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), -kPi);
  EXPECT_NEAR(wrapAngle(1.5 * kPi), -0.5 * kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-7.0 * kPi + 0.25), -kPi + 0.25, 1e-12);
  EXPECT_NEAR(wrapAngle(0.3), 0.3, 1e-15);
}

TEST(PoseErrors, RmseExceedsMeanForVaryingError) {
  const Trajectory gt = arcGroundTruth();
  // Lateral error growing linearly from 0 to 0.2 m over the run.
  const double duration = fixtures::secondsSinceStart(gt.endStamp());
  const Trajectory est = fixtures::transformed(gt, [&](const StampedPose& pose) {
    const double left = 0.2 * fixtures::secondsSinceStart(pose.stamp) / duration;
    const double yaw = fixtures::yawOfPose(pose);
    StampedPose moved = pose;
    moved.position += left * Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
    return moved;
  });
  const Metrics m = evaluate(gt, est).metrics;
  EXPECT_NEAR(m.translation_m.mean, 0.1, 1e-9);
  EXPECT_NEAR(m.translation_m.max, 0.2, 1e-9);
  // A uniform ramp 0..a on n+1 samples: mean square a^2 (2n+1) / (6n).
  const auto n = static_cast<double>(gt.size() - 1);
  EXPECT_NEAR(m.translation_m.rmse, 0.2 * std::sqrt((2.0 * n + 1.0) / (6.0 * n)), 1e-9);
  EXPECT_GT(m.translation_m.rmse, m.translation_m.mean);
}

}  // namespace
}  // namespace duloc::eval
