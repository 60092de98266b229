// The port's RTK-INS error: its configured sigmas and correlation time, the datum offset per
// survey, twice the error at a stack, fix losses only near structures, seeded.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "duloc/sim/motion/rtk_ins_model.hpp"

namespace duloc::sim {
namespace {

StampedPose poseAt(double t_s) {
  StampedPose pose;
  pose.stamp = 5 * kNsPerSecond + fromSeconds(t_s);
  pose.position = Eigen::Vector3d(2.0 * t_s, 1.0, 0.5);
  return pose;
}

/// Errors of `model` sampled every dt_s for duration_s at a fixed structure distance.
std::vector<Eigen::Vector3d> positionErrors(RtkIns& model, double duration_s, double dt_s,
                                            double distance_m) {
  std::vector<Eigen::Vector3d> errors;
  for (double t = 0.0; t < duration_s; t += dt_s) {
    const StampedPose truth = poseAt(t);
    errors.push_back(model.measure(truth, distance_m).position - truth.position);
  }
  return errors;
}

TEST(RtkIns, HasTheConfiguredSigmasAboutTheDatum) {
  RtkInsParams params;
  params.seed = 11;
  RtkIns model(params);
  // 400 h at 1 Hz: about 6000 correlation times, so the sigma is known to ~1 %.
  const std::vector<Eigen::Vector3d> errors = positionErrors(model, 400.0 * 3600.0, 1.0, 50.0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& e : errors) {
    const Eigen::Vector3d d = e - model.datumOffset();
    sum += d;
    sum_sq += d.cwiseProduct(d);
  }
  const double n = static_cast<double>(errors.size());
  const Eigen::Vector3d sigma = (sum_sq / n - (sum / n).cwiseProduct(sum / n)).cwiseSqrt();
  EXPECT_NEAR(sigma.x(), 0.03, 0.03 * 0.06);
  EXPECT_NEAR(sigma.y(), 0.03, 0.03 * 0.06);
  EXPECT_NEAR(sigma.z(), 0.06, 0.06 * 0.06);
  EXPECT_LT((sum / n).head<2>().norm(), 0.003);
}

TEST(RtkIns, IsCorrelatedOverItsTimeConstant) {
  RtkInsParams params;
  params.seed = 5;
  RtkIns model(params);
  const std::vector<Eigen::Vector3d> errors = positionErrors(model, 400.0 * 3600.0, 10.0, 50.0);
  // First-order Gauss-Markov: autocorrelation exp(-lag / tau) = e^-1 at lag = tau = 120 s.
  const std::size_t lag = 12;
  double c0 = 0.0;
  double c_tau = 0.0;
  for (std::size_t i = 0; i + lag < errors.size(); ++i) {
    const double a = errors[i].x() - model.datumOffset().x();
    c0 += a * a;
    c_tau += a * (errors[i + lag].x() - model.datumOffset().x());
  }
  EXPECT_NEAR(c_tau / c0, std::exp(-1.0), 0.03);
}

TEST(RtkIns, DatumIsConstantPerSurveyWithItsSigmaOverSurveys) {
  double sum_sq_h = 0.0;
  double sum_sq_v = 0.0;
  const int surveys = 4000;
  for (int s = 0; s < surveys; ++s) {
    RtkInsParams params;
    params.seed = static_cast<std::uint64_t>(1000 + s);
    const RtkIns model(params);
    sum_sq_h += model.datumOffset().head<2>().squaredNorm() / 2.0;
    sum_sq_v += model.datumOffset().z() * model.datumOffset().z();
  }
  EXPECT_NEAR(std::sqrt(sum_sq_h / surveys), 0.02, 0.02 * 0.05);
  EXPECT_NEAR(std::sqrt(sum_sq_v / surveys), 0.03, 0.03 * 0.05);
}

TEST(RtkIns, DoublesThePositionErrorAtAStructureAndIsSeeded) {
  RtkInsParams params;
  params.seed = 3;
  RtkIns open_sky(params);
  RtkIns at_stack(params);
  RtkIns halfway(params);
  for (double t = 0.0; t < 600.0; t += 0.02) {
    const StampedPose truth = poseAt(t);
    const Eigen::Vector3d e_open =
        open_sky.measure(truth, 25.0).position - truth.position - open_sky.datumOffset();
    const Eigen::Vector3d e_stack =
        at_stack.measure(truth, 0.0).position - truth.position - at_stack.datumOffset();
    const Eigen::Vector3d e_half =
        halfway.measure(truth, 5.0).position - truth.position - halfway.datumOffset();
    ASSERT_LT((e_stack - 2.0 * e_open).norm(), 1e-12);
    ASSERT_LT((e_half - 1.5 * e_open).norm(), 1e-12);
  }
  EXPECT_DOUBLE_EQ(open_sky.structureScale(10.0), 1.0);
  EXPECT_DOUBLE_EQ(open_sky.structureScale(0.0), 2.0);
}

TEST(RtkIns, LosesItsFixForSecondsNearStructuresOnly) {
  RtkIns far(rtkReferenceParams(9));
  RtkIns near(rtkReferenceParams(9));
  int far_lost = 0;
  int near_lost = 0;
  int outages = 0;
  bool was_lost = false;
  const int samples = 50 * 3600;  // one hour at 50 Hz
  for (int k = 0; k < samples; ++k) {
    const StampedPose truth = poseAt(0.02 * k);
    far.measure(truth, 30.0);
    near.measure(truth, 3.0);
    far_lost += far.hasFix() ? 0 : 1;
    near_lost += near.hasFix() ? 0 : 1;
    if (!near.hasFix() && !was_lost) ++outages;
    was_lost = !near.hasFix();
  }
  EXPECT_EQ(far_lost, 0);
  // 0.02 losses per second of 2..8 s each: ~70 outages, ~10 % of the time without a fix.
  EXPECT_GT(outages, 40);
  EXPECT_LT(outages, 100);
  const double mean_length_s = 0.02 * near_lost / outages;
  EXPECT_GT(mean_length_s, 4.0);
  EXPECT_LT(mean_length_s, 6.0);
}

TEST(RtkIns, RejectsBadParametersNamingTheField) {
  RtkInsParams params;
  params.structure_factor = 0.5;
  try {
    RtkIns model(params);
    FAIL() << "accepted structure_factor 0.5";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("structure_factor"), std::string::npos);
  }
}

}  // namespace
}  // namespace duloc::sim
