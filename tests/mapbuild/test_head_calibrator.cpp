// Head self-calibration: the mount Jacobian against numeric differences, the plane adjustment's
// gradient against the numeric change of its cost, and the calibration on a synthetic survey:
// known head errors recovered, a calibrated rig left at zero, the common height left nominal.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "duloc/common/angles.hpp"
#include "duloc/mapbuild/calibration_samples.hpp"
#include "duloc/mapbuild/head_calibrator.hpp"
#include "duloc/mapbuild/plane_adjustment.hpp"
#include "synthetic_survey.hpp"

namespace duloc::mapbuild {
namespace {

MountCorrection correction(const Eigen::Vector3d& rotation_deg,
                           const Eigen::Vector3d& translation_m) {
  MountCorrection c;
  c.rotation_rad = rotation_deg * kRadPerDeg;
  c.translation_m = translation_m;
  return c;
}

CalibrationSamples samplesOf(const testing::SyntheticSurvey& survey, int points_per_head = 3000) {
  CalibrationSampleParams params;
  params.points_per_head = points_per_head;
  CalibrationSamples samples(survey.nominal, survey.T_map_imu, params);
  for (const LidarSweep& sweep : survey.sweeps) samples.addSweep(sweep);
  return samples;
}

double residual(const Eigen::Vector3d& n_map, const Eigen::Vector3d& c_map,
                const Eigen::Isometry3d& T_map_nominal, const MountCorrection& correction,
                const Eigen::Vector3d& p_head) {
  return n_map.dot(T_map_nominal * (correction.transform() * p_head) - c_map);
}

TEST(MountCorrection, JacobianMatchesNumericDifferences) {
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss;
  auto random3 = [&](double scale) -> Eigen::Vector3d {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v(i) = scale * gauss(rng);
    return v;
  };
  for (int trial = 0; trial < 20; ++trial) {
    const MountCorrection c = correction(random3(0.5), random3(0.03));
    Eigen::Isometry3d T_map_nominal = Eigen::Isometry3d::Identity();
    T_map_nominal.linear() = MountCorrection{random3(1.0), {}}.rotation();
    T_map_nominal.translation() = random3(100.0);
    const Eigen::Vector3d n_map = random3(1.0).normalized();
    const Eigen::Vector3d c_map = random3(30.0);
    const Eigen::Vector3d p_head = random3(20.0);
    const RowVector6d J =
        mountJacobian(T_map_nominal.linear().transpose() * n_map, p_head, c.rotation());
    for (int i = 0; i < 6; ++i) {
      Vector6d delta = Vector6d::Zero();
      delta(i) = 1e-6;
      const double numeric = (residual(n_map, c_map, T_map_nominal, c.plus(delta), p_head) -
                              residual(n_map, c_map, T_map_nominal, c.plus(-delta), p_head)) /
                             2e-6;
      EXPECT_NEAR(J(i), numeric, 1e-6 * std::max(1.0, std::abs(numeric)))
          << "trial " << trial << " dof " << i;
    }
  }
}

TEST(MountCorrection, AppliesInTheHeadFrameAsTheSimulatorDrawsIt) {
  Eigen::Isometry3d T_base_head = Eigen::Isometry3d::Identity();
  T_base_head.linear() = Eigen::AngleAxisd(M_PI / 4.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_base_head.translation() = Eigen::Vector3d(7.2, 1.3, 1.05);
  const MountCorrection c = correction({0.0, 0.0, 1.0}, {0.01, 0.0, 0.0});
  const Eigen::Isometry3d T = c.applyTo(T_base_head);
  // The translation is along the head's x (45 deg in base), the rotation adds to its yaw.
  EXPECT_TRUE(T.translation().isApprox(
      Eigen::Vector3d(7.2 + 0.01 * M_SQRT1_2, 1.3 + 0.01 * M_SQRT1_2, 1.05), 1e-12));
  EXPECT_NEAR(Eigen::AngleAxisd(T.linear()).angle(), 46.0 * kRadPerDeg, 1e-12);
}

TEST(PlaneAdjustment, GradientIsTheNumericChangeOfTheRefittedCost) {
  const testing::SyntheticSurvey survey =
      testing::makeSyntheticSurvey({correction({0.2, -0.15, 0.1}, {0.01, -0.01, 0.0}),
                                    correction({-0.1, 0.2, -0.2}, {0.0, 0.01, 0.01})},
                                   4.0);
  const CalibrationSamples samples = samplesOf(survey, 1000);
  PlaneAdjustmentParams params;
  params.cauchy_m =
      1e3;  // least squares: the fitted plane is then the optimum the gradient assumes
  const std::vector<MountCorrection> at(2);
  const NormalEquations ne = linearizePlaneAdjustment(samples, at, params);
  ASSERT_GT(ne.planes, 500u);
  ASSERT_GT(ne.g.norm(), 0.0);
  for (Eigen::Index i = 0; i < 12; ++i) {
    Vector6d delta = Vector6d::Zero();
    delta(i % 6) = 1e-7;
    std::vector<MountCorrection> plus = at;
    std::vector<MountCorrection> minus = at;
    plus[static_cast<std::size_t>(i / 6)] = at[static_cast<std::size_t>(i / 6)].plus(delta);
    minus[static_cast<std::size_t>(i / 6)] = at[static_cast<std::size_t>(i / 6)].plus(-delta);
    const double numeric = (linearizePlaneAdjustment(samples, plus, params).cost -
                            linearizePlaneAdjustment(samples, minus, params).cost) /
                           2e-7;
    EXPECT_NEAR(ne.g(i), numeric, 1e-3 * ne.g.cwiseAbs().maxCoeff()) << "dof " << i;
  }
}

TEST(CalibrationSamples, PutEachHeadsPointsInItsOwnFrameWithItsMountsPose) {
  const testing::SyntheticSurvey survey =
      testing::makeSyntheticSurvey({MountCorrection{}, MountCorrection{}}, 30.0);
  CalibrationSampleParams params;
  params.points_per_head = 200;
  CalibrationSamples samples(survey.nominal, survey.T_map_imu, params);
  samples.addSweep(survey.sweeps.front());
  ASSERT_EQ(samples.headCount(), 2u);
  const Eigen::Isometry3d T_map_base =
      survey.T_map_imu.poses().front().transform() * survey.nominal.imu.T_base_imu.inverse();
  for (std::size_t h = 0; h < 2; ++h) {
    ASSERT_GT(samples.head(h).size(), 150u);
    ASSERT_LE(samples.head(h).size(), 210u);
    const Eigen::Isometry3d T_map_head = T_map_base * survey.nominal.heads[h].T_base_head;
    for (const HeadSample& s : samples.head(h)) {
      EXPECT_TRUE(
          s.q_map_nominal.cast<double>().toRotationMatrix().isApprox(T_map_head.linear(), 1e-6));
      EXPECT_TRUE((s.t_map_nominal.cast<double>() + samples.origin())
                      .isApprox(T_map_head.translation(), 1e-6));
      const double range = s.p_head.norm();
      EXPECT_GE(range, params.min_range_m);
      EXPECT_LE(range, params.max_range_m);
    }
  }
}

HeadCalibrationParams fastParams() {
  HeadCalibrationParams params;
  params.jackknife_blocks = 0;
  return params;
}

void expectRecovered(const HeadCalibrationResult& result, const std::vector<MountCorrection>& truth,
                     double rotation_tolerance_deg, double translation_tolerance_m) {
  ASSERT_EQ(result.heads.size(), truth.size());
  for (std::size_t h = 0; h < truth.size(); ++h) {
    const MountCorrection& estimate = result.heads[h].correction;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(estimate.rotation_rad(i) / kRadPerDeg, truth[h].rotation_rad(i) / kRadPerDeg,
                  rotation_tolerance_deg)
          << "head " << h << " rotation axis " << i;
      EXPECT_NEAR(estimate.translation_m(i), truth[h].translation_m(i), translation_tolerance_m)
          << "head " << h << " translation axis " << i;
    }
  }
}

TEST(HeadCalibrator, RecoversKnownHeadMountErrors) {
  // 0.2-0.35 deg per axis (a head tilted 0.3 deg puts a point 16 cm off at 30 m) and 1-2 cm
  // sideways; the heights differ by the same amount up and down, so their mean (which only
  // lifts the whole map and is not observed) is zero.
  const std::vector<MountCorrection> truth = {correction({0.3, -0.25, 0.2}, {0.015, -0.01, 0.01}),
                                              correction({-0.2, 0.35, -0.3}, {-0.01, 0.02, -0.01})};
  const testing::SyntheticSurvey survey = testing::makeSyntheticSurvey(truth, 3.0);
  const CalibrationSamples samples = samplesOf(survey, 2000);
  const HeadCalibrationResult result = HeadCalibrator(fastParams()).calibrate(samples);
  EXPECT_TRUE(result.converged);
  EXPECT_LE(result.iterations, 6);
  EXPECT_EQ(result.estimated_dofs, 12u);
  EXPECT_EQ(result.observed_dofs, 11u);
  expectRecovered(result, truth, 0.01, 0.003);
  EXPECT_LT(result.history.back().rms_residual_m, 0.5 * result.history.front().rms_residual_m);
}

TEST(HeadCalibrator, LeavesACalibratedRigAtZero) {
  const std::vector<MountCorrection> truth(2);
  const testing::SyntheticSurvey survey = testing::makeSyntheticSurvey(truth, 3.0);
  const HeadCalibrationResult result =
      HeadCalibrator(fastParams()).calibrate(samplesOf(survey, 2000));
  EXPECT_TRUE(result.converged);
  expectRecovered(result, truth, 0.003, 0.001);
}

TEST(HeadCalibrator, LeavesTheHeadsCommonHeightAtTheNominalMount) {
  // Both heads 3 cm higher than drawn: the map moves up 3 cm as a whole, which no comparison of
  // the survey with itself can see (the INS gives the IMU's height, not the heads').
  const std::vector<MountCorrection> truth = {correction({0.0, 0.0, 0.0}, {0.0, 0.0, 0.03}),
                                              correction({0.0, 0.0, 0.0}, {0.0, 0.0, 0.03})};
  const testing::SyntheticSurvey survey = testing::makeSyntheticSurvey(truth, 3.0);
  const HeadCalibrationResult result =
      HeadCalibrator(fastParams()).calibrate(samplesOf(survey, 2000));
  ASSERT_EQ(result.unobserved.cols(), 1);
  // The unobserved direction is the two heights together (dofs 5 and 11).
  EXPECT_NEAR(std::abs(result.unobserved(5, 0)), M_SQRT1_2, 0.02);
  EXPECT_NEAR(std::abs(result.unobserved(11, 0)), M_SQRT1_2, 0.02);
  EXPECT_LT(result.information_ratios(0), 25.0);
  EXPECT_GT(result.information_ratios(1), 100.0);
  expectRecovered(result, std::vector<MountCorrection>(2), 0.003, 0.001);
  // Its sigma is the prior's.
  EXPECT_NEAR(result.heads[0].translation_sigma_m.z(),
              HeadCalibrationParams{}.prior_translation_sigma_m * M_SQRT1_2, 1e-3);
}

TEST(HeadCalibrator, RotationsOnlyKeepTheNominalTranslationsAndJackknifeGivesSigmas) {
  const std::vector<MountCorrection> truth = {
      correction({0.3, -0.25, 0.2}, Eigen::Vector3d::Zero()),
      correction({-0.2, 0.35, -0.3}, Eigen::Vector3d::Zero())};
  const testing::SyntheticSurvey survey = testing::makeSyntheticSurvey(truth, 3.0);
  HeadCalibrationParams params;
  params.estimate_translation = false;
  params.jackknife_blocks = 3;
  const HeadCalibrationResult result = HeadCalibrator(params).calibrate(samplesOf(survey, 1000));
  EXPECT_EQ(result.estimated_dofs, 6u);
  EXPECT_EQ(result.observed_dofs, 6u);
  expectRecovered(result, truth, 0.01, 1e-12);
  for (const HeadMountEstimate& head : result.heads) {
    EXPECT_GT(head.rotation_sigma_rad.minCoeff(), 0.0);
    EXPECT_LT(head.rotation_sigma_rad.maxCoeff(), 0.02 * kRadPerDeg);
    EXPECT_EQ(head.translation_sigma_m, Eigen::Vector3d::Zero());
  }
}

TEST(HeadCalibrator, RejectsBadParameters) {
  HeadCalibrationParams params;
  params.jackknife_blocks = 1;
  EXPECT_THROW(HeadCalibrator{params}, std::invalid_argument);
  params = HeadCalibrationParams{};
  params.prior_rotation_sigma_rad = 0.0;
  EXPECT_THROW(HeadCalibrator{params}, std::invalid_argument);
  params = HeadCalibrationParams{};
  params.planes.voxel_m = -1.0;
  EXPECT_THROW(HeadCalibrator{params}, std::invalid_argument);
}

}  // namespace
}  // namespace duloc::mapbuild
