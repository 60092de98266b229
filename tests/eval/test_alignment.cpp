// SE(3) alignment: it must remove a rigid map-frame error and nothing else.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/eval/alignment.hpp"
#include "duloc/eval/evaluation.hpp"
#include "eval_fixtures.hpp"

namespace duloc::eval {
namespace {

using fixtures::kGtPeriodNs;
using fixtures::kStartNs;

Trajectory arcGroundTruth() {
  return fixtures::sample(fixtures::circleArc, kStartNs, kStartNs + 20 * kNsPerSecond, kGtPeriodNs);
}

Trajectory rigidlyMoved(const Trajectory& gt, const Eigen::Isometry3d& T_estmap_map) {
  return fixtures::transformed(gt, [&](const StampedPose& pose) {
    return StampedPose::fromTransform(pose.stamp, T_estmap_map * pose.transform());
  });
}

EvalParams aligned() {
  EvalParams params;
  params.align = true;
  return params;
}

TEST(Alignment, ConstantOffsetIsRemoved) {
  const Trajectory gt = arcGroundTruth();
  const Eigen::Vector3d offset(1.0, -2.0, 0.5);
  const Trajectory est = rigidlyMoved(gt, Eigen::Isometry3d(Eigen::Translation3d(offset)));

  const EvalReport plain = evaluate(gt, est);
  EXPECT_NEAR(plain.metrics.translation_m.mean, offset.norm(), 1e-9);
  EXPECT_NEAR(plain.availability.share, 0.0, 1e-12);

  const EvalReport report = evaluate(gt, est, aligned());
  EXPECT_LT(report.metrics.translation_m.max, 1e-6);
  EXPECT_LT(report.metrics.yaw_abs_rad.max, 1e-9);
  EXPECT_NEAR((report.T_map_estmap.translation() + offset).norm(), 0.0, 1e-6);
  EXPECT_NEAR(Eigen::AngleAxisd(report.T_map_estmap.rotation()).angle(), 0.0, 1e-9);
  EXPECT_NEAR(report.availability.share, 1.0, 1e-12);
}

struct RotationCase {
  const char* name;
  Eigen::Vector3d axis;
  double angle_rad;
};

void PrintTo(const RotationCase& c, std::ostream* os) { *os << c.name; }

class RotationAboutStart : public ::testing::TestWithParam<RotationCase> {};

TEST_P(RotationAboutStart, IsRemoved) {
  const Trajectory gt = arcGroundTruth();
  const Eigen::Vector3d p_start = gt.poses().front().position;
  const RotationCase& c = GetParam();
  const Eigen::Isometry3d T_estmap_map = Eigen::Translation3d(p_start) *
                                         Eigen::AngleAxisd(c.angle_rad, c.axis.normalized()) *
                                         Eigen::Translation3d(-p_start);
  const Trajectory est = rigidlyMoved(gt, T_estmap_map);

  // Without alignment each point is off by its distance r from the start and the rotation;
  // for a rotation about z in the plane of the path, the chord 2 r sin(angle / 2).
  double max_expected = 0.0;
  for (const StampedPose& pose : gt.poses()) {
    max_expected = std::max(max_expected, (T_estmap_map * pose.position - pose.position).norm());
  }
  const EvalReport plain = evaluate(gt, est);
  EXPECT_NEAR(plain.metrics.translation_m.max, max_expected, 1e-9);
  EXPECT_GT(plain.metrics.translation_m.max, 1.0);
  EXPECT_NEAR(plain.metrics.translation_m.min, 0.0, 1e-9);

  const EvalReport report = evaluate(gt, est, aligned());
  EXPECT_LT(report.metrics.translation_m.max, 1e-6);
  EXPECT_LT(report.metrics.yaw_abs_rad.max, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(report.T_map_estmap.rotation()).angle(), c.angle_rad, 1e-9);
  EXPECT_TRUE(report.T_map_estmap.isApprox(T_estmap_map.inverse(), 1e-9));
}

INSTANTIATE_TEST_SUITE_P(
    Axes, RotationAboutStart,
    ::testing::Values(RotationCase{"YawFiveDegrees", Eigen::Vector3d::UnitZ(), degToRad(5.0)},
                      RotationCase{"TiltedAxis", Eigen::Vector3d(0.3, -0.2, 1.0), 0.2}),
    [](const ::testing::TestParamInfo<RotationCase>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(Alignment, ChordFormulaOnPlanarYaw) {
  // Independent of the loop above: rotating a point at distance r about the start by theta in
  // the plane moves it by 2 r sin(theta / 2).
  const Trajectory gt = arcGroundTruth();
  const Eigen::Vector3d p_start = gt.poses().front().position;
  const double theta = 0.1;
  const Eigen::Isometry3d T = Eigen::Translation3d(p_start) *
                              Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) *
                              Eigen::Translation3d(-p_start);
  const double r_end = (gt.poses().back().position - p_start).norm();
  const EvalReport plain = evaluate(gt, rigidlyMoved(gt, T));
  EXPECT_NEAR(plain.errors.back().translation_m, 2.0 * r_end * std::sin(theta / 2.0), 1e-9);
}

TEST(Alignment, LeavesNonRigidErrorInPlace) {
  // A lateral error that flips sign halfway cannot be aligned away.
  const Trajectory gt = arcGroundTruth();
  const StampNs middle = kStartNs + 10 * kNsPerSecond;
  const Trajectory est = fixtures::transformed(gt, [&](const StampedPose& pose) {
    const double yaw = fixtures::yawOfPose(pose);
    const double left = pose.stamp < middle ? 0.1 : -0.1;
    StampedPose moved = pose;
    moved.position += left * Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
    return moved;
  });
  const EvalReport report = evaluate(gt, est, aligned());
  EXPECT_GT(report.metrics.translation_m.mean, 0.03);
  EXPECT_LE(report.metrics.translation_m.rmse, 0.1 + 1e-9);  // alignment never makes it worse
}

TEST(Alignment, StraightLineIsDegenerate) {
  const Trajectory gt =
      fixtures::sample(fixtures::straightLine, kStartNs, kStartNs + 10 * kNsPerSecond, kGtPeriodNs);
  try {
    evaluate(gt, gt, aligned());
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("line"), std::string::npos) << error.what();
  }
}

TEST(Alignment, NeedsThreePoses) {
  const Trajectory gt = arcGroundTruth();
  const Association association = associate(gt, Trajectory({gt.poses()[0], gt.poses()[100]}));
  ASSERT_EQ(association.pairs.size(), 2u);
  EXPECT_THROW(umeyamaAlignment(association.pairs), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::eval
