// Association: ground truth interpolated at estimate stamps, and the estimates it must skip.
#include <gtest/gtest.h>

#include "duloc/eval/association.hpp"
#include "duloc/eval/evaluation.hpp"
#include "eval_fixtures.hpp"

namespace duloc::eval {
namespace {

using fixtures::kGtPeriodNs;
using fixtures::kStartNs;

constexpr StampNs kTenSecondsNs = 10 * kNsPerSecond;

struct RateCase {
  const char* name;
  StampNs est_period_ns;
};

void PrintTo(const RateCase& c, std::ostream* os) { *os << c.name; }

class InterpolationAtRate : public ::testing::TestWithParam<RateCase> {};

// Linear interpolation is exact on a constant-velocity straight line, so an estimate sampled
// from the true motion must score zero error at every stamp, between GT samples too.
TEST_P(InterpolationAtRate, ExactOnConstantVelocityLine) {
  const Trajectory gt =
      fixtures::sample(fixtures::straightLine, kStartNs, kStartNs + kTenSecondsNs, kGtPeriodNs);
  const Trajectory est = fixtures::sample(fixtures::straightLine, kStartNs,
                                          kStartNs + kTenSecondsNs, GetParam().est_period_ns);
  const Association association = associate(gt, est);
  ASSERT_EQ(association.pairs.size(), est.size());
  EXPECT_EQ(association.skipped_outside_gt, 0u);
  EXPECT_EQ(association.skipped_gt_gap, 0u);
  std::size_t between_gt_samples = 0;
  for (const PosePair& pair : association.pairs) {
    EXPECT_EQ(pair.gt.stamp, pair.est.stamp);
    const StampedPose truth = fixtures::straightLine(pair.est.stamp);
    EXPECT_NEAR((pair.gt.position - truth.position).norm(), 0.0, 1e-9);
    EXPECT_NEAR(pair.gt.orientation.angularDistance(truth.orientation), 0.0, 1e-9);
    if ((pair.est.stamp - kStartNs) % kGtPeriodNs != 0) ++between_gt_samples;
  }
  EXPECT_GT(between_gt_samples, est.size() / 3);

  const EvalReport report = evaluate(gt, est);
  EXPECT_LT(report.metrics.translation_m.max, 1e-9);
  EXPECT_LT(report.metrics.yaw_abs_rad.max, 1e-9);
  EXPECT_EQ(report.metrics.poses, est.size());
}

INSTANTIATE_TEST_SUITE_P(Rates, InterpolationAtRate,
                         ::testing::Values(RateCase{"Est100Hz", fixtures::kEst100HzNs},
                                           RateCase{"Est20Hz", fixtures::kEst20HzNs}),
                         [](const ::testing::TestParamInfo<RateCase>& param_info) {
                           return std::string(param_info.param.name);
                         });

// Slerp is exact for a constant yaw rate, so the interpolated heading matches the true one.
TEST(Association, SlerpExactAtConstantYawRate) {
  const fixtures::Motion spin = [](StampNs stamp) {
    StampedPose pose;
    pose.stamp = stamp;
    pose.orientation = fixtures::yawQuaternion(0.7 * fixtures::secondsSinceStart(stamp));
    return pose;
  };
  const Trajectory gt = fixtures::sample(spin, kStartNs, kStartNs + kTenSecondsNs, kGtPeriodNs);
  const Trajectory est =
      fixtures::sample(spin, kStartNs, kStartNs + kTenSecondsNs, fixtures::kEst100HzNs);
  const EvalReport report = evaluate(gt, est);
  EXPECT_LT(report.metrics.yaw_abs_rad.max, 1e-9);
  EXPECT_EQ(report.metrics.poses, est.size());
}

TEST(Association, SkipsAndCountsEstimatesOutsideGroundTruthSpan) {
  const Trajectory gt =
      fixtures::sample(fixtures::straightLine, kStartNs, kStartNs + kTenSecondsNs, kGtPeriodNs);
  // One second of estimates before and after the ground truth: 100 poses on each side.
  const Trajectory est =
      fixtures::sample(fixtures::straightLine, kStartNs - kNsPerSecond,
                       kStartNs + kTenSecondsNs + kNsPerSecond, fixtures::kEst100HzNs);
  const Association association = associate(gt, est);
  EXPECT_EQ(association.estimates_total, est.size());
  EXPECT_EQ(association.skipped_outside_gt, 200u);
  EXPECT_EQ(association.skipped_gt_gap, 0u);
  EXPECT_EQ(association.pairs.size(), est.size() - 200u);
  EXPECT_EQ(association.pairs.front().est.stamp, kStartNs);
  EXPECT_EQ(association.pairs.back().est.stamp, kStartNs + kTenSecondsNs);
}

TEST(Association, SkipsAndCountsEstimatesInGroundTruthGaps) {
  const StampNs gap_begin = kStartNs + 4 * kNsPerSecond;
  const StampNs gap_end = kStartNs + 6 * kNsPerSecond;
  const Trajectory gt = fixtures::without(
      fixtures::sample(fixtures::straightLine, kStartNs, kStartNs + kTenSecondsNs, kGtPeriodNs),
      [&](StampNs stamp) { return stamp > gap_begin && stamp < gap_end; });
  const Trajectory est = fixtures::sample(fixtures::straightLine, kStartNs,
                                          kStartNs + kTenSecondsNs, fixtures::kEst100HzNs);
  const Association association = associate(gt, est);
  // Estimates strictly inside (4 s, 6 s) at 100 Hz: 4.01 ... 5.99.
  const auto inside_gap =
      static_cast<std::size_t>((gap_end - gap_begin) / fixtures::kEst100HzNs - 1);
  EXPECT_EQ(association.skipped_gt_gap, inside_gap);
  EXPECT_EQ(association.skipped_outside_gt, 0u);
  EXPECT_EQ(association.pairs.size(), est.size() - inside_gap);

  // A gap shorter than max_gt_gap_s is interpolated across.
  AssociationParams tolerant;
  tolerant.max_gt_gap_s = 2.5;
  EXPECT_EQ(associate(gt, est, tolerant).skipped_gt_gap, 0u);
}

TEST(Association, NoOverlapIsAnErrorOfEvaluate) {
  const Trajectory gt =
      fixtures::sample(fixtures::straightLine, kStartNs, kStartNs + kTenSecondsNs, kGtPeriodNs);
  const Trajectory est = fixtures::sample(fixtures::straightLine, kStartNs + 20 * kNsPerSecond,
                                          kStartNs + 30 * kNsPerSecond, fixtures::kEst100HzNs);
  const Association association = associate(gt, est);
  EXPECT_TRUE(association.pairs.empty());
  EXPECT_EQ(association.skipped_outside_gt, est.size());
  try {
    evaluate(gt, est);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("overlap"), std::string::npos) << error.what();
  }
}

TEST(Association, RejectsNonPositiveGapLimit) {
  AssociationParams params;
  params.max_gt_gap_s = 0.0;
  EXPECT_THROW(associate(Trajectory(), Trajectory(), params), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::eval
