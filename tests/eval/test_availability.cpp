// Availability: the share of ground-truth time covered by estimates within the error threshold.
#include <gtest/gtest.h>

#include "duloc/eval/availability.hpp"
#include "duloc/eval/evaluation.hpp"
#include "eval_fixtures.hpp"

namespace duloc::eval {
namespace {

using fixtures::kEst100HzNs;
using fixtures::kGtPeriodNs;
using fixtures::kStartNs;

constexpr StampNs kDurationNs = 10 * kNsPerSecond;

Trajectory groundTruth() {
  return fixtures::sample(fixtures::circleArc, kStartNs, kStartNs + kDurationNs, kGtPeriodNs);
}

Trajectory perfectEstimate(StampNs period_ns) {
  return fixtures::sample(fixtures::circleArc, kStartNs, kStartNs + kDurationNs, period_ns);
}

EvalParams withMaxDt(double max_dt_s) {
  EvalParams params;
  params.max_dt_s = max_dt_s;
  return params;
}

double seconds(StampNs ns) { return toSeconds(ns); }

TEST(Availability, FullWhenEveryEstimateIsGood) {
  for (const StampNs period : {kEst100HzNs, fixtures::kEst20HzNs, StampNs{100'000'000}}) {
    const EvalReport report = evaluate(groundTruth(), perfectEstimate(period));
    EXPECT_DOUBLE_EQ(report.availability.share, 1.0) << "period " << period;
    EXPECT_NEAR(report.availability.gt_time_s, seconds(kDurationNs), 1e-9);
  }
}

class AvailabilityDropout : public ::testing::TestWithParam<double> {};

// Estimates are missing strictly inside (2 s, 4 s). A 20 ms GT interval stays covered while a
// kept estimate lies within max_dt of it, so the uncovered time is the dropout less one GT
// period and max_dt at each side (max_dt chosen on the 20 ms grid to keep that exact).
TEST_P(AvailabilityDropout, ReducesAvailabilityByTheDroppedShare) {
  const double max_dt_s = GetParam();
  const StampNs drop_begin = kStartNs + 2 * kNsPerSecond;
  const StampNs drop_end = kStartNs + 4 * kNsPerSecond;
  const Trajectory est = fixtures::without(perfectEstimate(kEst100HzNs), [&](StampNs stamp) {
    return stamp > drop_begin && stamp < drop_end;
  });
  const EvalReport report = evaluate(groundTruth(), est, withMaxDt(max_dt_s));
  const double lost_s =
      seconds(drop_end - drop_begin) - 2.0 * seconds(kGtPeriodNs) - 2.0 * max_dt_s;
  EXPECT_NEAR(report.availability.share, 1.0 - lost_s / seconds(kDurationNs), 1e-12);
  EXPECT_NEAR(report.availability.covered_s, seconds(kDurationNs) - lost_s, 1e-9);
  EXPECT_EQ(report.metrics.poses, est.size());
}

INSTANTIATE_TEST_SUITE_P(MaxDt, AvailabilityDropout, ::testing::Values(0.0, 0.02, 0.04, 0.2));

TEST(Availability, ErrorAboveThresholdCountsAsUnavailable) {
  // 0.3 m off for t in [6 s, 8 s): the same as missing, with max_dt = 0 one GT interval at each
  // end of the bad stretch is still touched by a good estimate.
  const Trajectory gt = groundTruth();
  const StampNs bad_begin = kStartNs + 6 * kNsPerSecond;
  const StampNs bad_end = kStartNs + 8 * kNsPerSecond;
  const Trajectory est =
      fixtures::transformed(perfectEstimate(kEst100HzNs), [&](const StampedPose& pose) {
        StampedPose moved = pose;
        if (pose.stamp >= bad_begin && pose.stamp < bad_end) moved.position.z() += 0.3;
        return moved;
      });
  const EvalReport report = evaluate(gt, est, withMaxDt(0.0));
  // Good estimates at <= 5.99 s and >= 8.00 s: intervals from 6.00 to 7.98 s are uncovered.
  const double lost_s = seconds(bad_end - bad_begin) - seconds(kGtPeriodNs);
  EXPECT_NEAR(report.availability.share, 1.0 - lost_s / seconds(kDurationNs), 1e-12);

  EvalParams loose = withMaxDt(0.0);
  loose.threshold_m = 0.35;
  EXPECT_DOUBLE_EQ(evaluate(gt, est, loose).availability.share, 1.0);
}

TEST(Availability, LateStartAndEarlyStopCountAsUnavailable) {
  // Estimates only over [3 s, 8 s]: covered GT time with max_dt = 0 is 5 s plus the interval
  // touching each end.
  const Trajectory est = fixtures::sample(fixtures::circleArc, kStartNs + 3 * kNsPerSecond,
                                          kStartNs + 8 * kNsPerSecond, kEst100HzNs);
  const EvalReport report = evaluate(groundTruth(), est, withMaxDt(0.0));
  const double covered_s = 5.0 + 2.0 * seconds(kGtPeriodNs);
  EXPECT_NEAR(report.availability.covered_s, covered_s, 1e-9);
  EXPECT_NEAR(report.availability.share, covered_s / seconds(kDurationNs), 1e-12);
}

TEST(Availability, GroundTruthGapsAreNotGroundTruthTime) {
  const StampNs gap_begin = kStartNs + 4 * kNsPerSecond;
  const StampNs gap_end = kStartNs + 6 * kNsPerSecond;
  const Trajectory gt = fixtures::without(
      groundTruth(), [&](StampNs stamp) { return stamp > gap_begin && stamp < gap_end; });
  const EvalReport report = evaluate(gt, perfectEstimate(kEst100HzNs));
  EXPECT_NEAR(report.availability.gt_time_s, seconds(kDurationNs - (gap_end - gap_begin)), 1e-9);
  EXPECT_DOUBLE_EQ(report.availability.share, 1.0);
  EXPECT_GT(report.skipped_gt_gap, 0u);
}

TEST(Availability, DirectCallOnUnsortedErrors) {
  const Trajectory gt = groundTruth();
  // Two good estimates, given out of order, each covering the GT intervals that contain it.
  std::vector<PoseError> errors(2);
  errors[0].stamp = kStartNs + 5 * kNsPerSecond + 10'000'000;  // inside one 20 ms interval
  errors[1].stamp = kStartNs + kNsPerSecond;                   // on a GT stamp: two intervals
  AvailabilityParams params;
  params.max_dt_s = 0.0;
  const Availability a = computeAvailability(gt, errors, params);
  EXPECT_NEAR(a.covered_s, 3.0 * seconds(kGtPeriodNs), 1e-12);
  params.threshold_m = -1.0;
  EXPECT_THROW(computeAvailability(gt, errors, params), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::eval
