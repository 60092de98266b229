// HeadCalibrator: each head's mount refined against the prior map (synthetic yard, known truth).
#include <gtest/gtest.h>

#include <random>

#include "duloc/common/angles.hpp"
#include "duloc/core/head_calibrator.hpp"
#include "duloc/core/so3.hpp"
#include "synthetic_yard.hpp"

namespace duloc::core {
namespace {

Eigen::Isometry3d mount(double x, double y, double z, double yaw_deg) {
  return Eigen::Translation3d(x, y, z) *
         Eigen::AngleAxisd(degToRad(yaw_deg), Eigen::Vector3d::UnitZ());
}

/// Two heads on opposite top corners, as the standard vehicle's, 16 rings each.
std::vector<HeadMount> nominalHeads() {
  HeadMount front;
  front.first_ring = 0;
  front.T_base_head = mount(7.2, 1.3, 1.05, 45.0);
  HeadMount rear;
  rear.first_ring = 16;
  rear.T_base_head = mount(-7.2, -1.3, 1.05, -135.0);
  return {front, rear};
}

Eigen::Isometry3d perturbed(const Eigen::Isometry3d& T, const Eigen::Vector3d& rotation,
                            const Eigen::Vector3d& translation) {
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  delta.linear() = expSO3(rotation);
  delta.translation() = translation;
  return T * delta;
}

/// The vehicle standing in the synthetic yard (base = imu), and a sweep of each head: points on
/// the yard's ground and walls as the head truly mounted sees them, fused with the NOMINAL mounts.
class HeadCalibrationScene {
 public:
  HeadCalibrationScene() {
    x_.R_map_imu = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    x_.p_map_imu = Eigen::Vector3d(2.0, -3.0, 1.35);  // 0.85 m above the ground plane z = 0.5
    x_.R_imu_lidar.setIdentity();
    x_.p_imu_lidar.setZero();
  }

  const State& state() const { return x_; }

  std::vector<TimedPoint> sweep(const std::vector<Eigen::Isometry3d>& true_mounts) {
    const std::vector<HeadMount> nominal = nominalHeads();
    std::vector<TimedPoint> points;
    for (std::size_t h = 0; h < nominal.size(); ++h) {
      for (int n = 0; n < 300; ++n) {
        const Eigen::Vector3d p_base_true =
            x_.R_map_imu.transpose() * (surfacePoint() - x_.p_map_imu);
        const Eigen::Vector3d p_head = true_mounts[h].inverse() * p_base_true;
        points.push_back({nominal[h].T_base_head * p_head, 0.0,
                          static_cast<std::uint16_t>(nominal[h].first_ring + n % 16)});
      }
    }
    return points;
  }

 private:
  /// A point on the ground (z = 0.5) or a wall (x = +-20.5, y = +-20.5, up to 4 m) of the yard.
  Eigen::Vector3d surfacePoint() {
    std::uniform_real_distribution<double> u(-19.0, 19.0);
    std::uniform_real_distribution<double> h(0.7, 3.8);
    switch (std::uniform_int_distribution<int>(0, 5)(rng_)) {
      case 0:
        return {20.5, u(rng_), h(rng_)};
      case 1:
        return {-20.5, u(rng_), h(rng_)};
      case 2:
        return {u(rng_), 20.5, h(rng_)};
      case 3:
        return {u(rng_), -20.5, h(rng_)};
      default:
        return {u(rng_), u(rng_), 0.5};
    }
  }

  State x_;
  std::mt19937 rng_{5};
};

const PriorMap& yard() {
  static const PriorMap map = testing::SyntheticYard::priorMap();
  return map;
}

/// Runs `sweeps` sweeps through correct() and observe() with the true pose held.
void calibrate(HeadCalibrator& calibrator, HeadCalibrationScene& scene,
               const std::vector<Eigen::Isometry3d>& truth, int sweeps) {
  for (int k = 0; k < sweeps; ++k) {
    std::vector<TimedPoint> points = scene.sweep(truth);
    calibrator.correct(points);
    calibrator.observe(scene.state(), points, yard(), 0.04);
  }
}

/// p_base of a head point under the correction (phi, rho): T_base_head (Exp(phi) p_head + rho).
Eigen::Vector3d correctedPoint(const HeadMount& head, const Eigen::Vector3d& phi,
                               const Eigen::Vector3d& rho, const Eigen::Vector3d& p_head) {
  return head.T_base_head * (expSO3(phi) * p_head + rho);
}

void expectJacobianMatchesNumeric(const HeadCalibrator& calibrator, int h) {
  const HeadMount head = nominalHeads()[static_cast<std::size_t>(h)];
  const HeadCorrection& c = calibrator.corrections()[static_cast<std::size_t>(h)];
  const Eigen::Vector3d p_head(12.0, -4.0, -1.8);
  const Eigen::Vector3d p_base = correctedPoint(head, c.rotation, c.translation, p_head);
  const Eigen::Matrix<double, 3, 6> J = calibrator.pointJacobian(h, p_base);
  constexpr double kStep = 1e-6;
  for (int i = 0; i < 3; ++i) {
    // Rotation: a right perturbation Exp(phi) Exp(d e_i).
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(i) * kStep;
    const Eigen::Vector3d phi_plus = logSO3(expSO3(c.rotation) * expSO3(e));
    const Eigen::Vector3d numeric_rotation =
        (correctedPoint(head, phi_plus, c.translation, p_head) - p_base) / kStep;
    EXPECT_LT((J.col(i) - numeric_rotation).norm(), 1e-4) << "rotation column " << i;
    const Eigen::Vector3d numeric_translation =
        (correctedPoint(head, c.rotation, c.translation + e, p_head) - p_base) / kStep;
    EXPECT_LT((J.col(3 + i) - numeric_translation).norm(), 1e-6) << "translation column " << i;
  }
}

TEST(HeadCalibrator, PointJacobianMatchesNumericDifferentiation) {
  HeadCalibrator calibrator({}, nominalHeads());
  expectJacobianMatchesNumeric(calibrator, 0);
  expectJacobianMatchesNumeric(calibrator, 1);
  // And away from zero: after calibrating a tilted rear head.
  HeadCalibrationScene scene;
  const std::vector<HeadMount> nominal = nominalHeads();
  calibrate(calibrator, scene,
            {nominal[0].T_base_head,
             perturbed(nominal[1].T_base_head, {0.003, 0.006, -0.002}, Eigen::Vector3d::Zero())},
            60);
  ASSERT_GT(calibrator.corrections()[1].rotation.norm(), 0.003);
  expectJacobianMatchesNumeric(calibrator, 1);
}

TEST(HeadCalibrator, RecoversATiltedHeadAndLeavesTheTrueOneAlone) {
  const std::vector<HeadMount> nominal = nominalHeads();
  const Eigen::Vector3d tilt(0.002, 0.005, -0.003);  // [rad] 0.3 deg: a bracket off its drawing
  HeadCalibrator calibrator({}, nominal);
  HeadCalibrationScene scene;
  calibrate(
      calibrator, scene,
      {nominal[0].T_base_head, perturbed(nominal[1].T_base_head, tilt, Eigen::Vector3d::Zero())},
      100);
  const auto& c = calibrator.corrections();
  EXPECT_LT((c[1].rotation - tilt).norm(), 3e-4) << c[1].rotation.transpose();
  EXPECT_LT(c[0].rotation.norm(), 3e-4) << c[0].rotation.transpose();
  EXPECT_EQ(c[1].steps, 20);                             // every 5th sweep
  EXPECT_EQ(c[1].translation, Eigen::Vector3d::Zero());  // not estimated by default
  // The corrected sweep now fits the map: the rear head's points lie on their planes.
  std::vector<TimedPoint> points = scene.sweep(
      {nominal[0].T_base_head, perturbed(nominal[1].T_base_head, tilt, Eigen::Vector3d::Zero())});
  calibrator.correct(points);
  double worst = 0.0;
  for (const TimedPoint& point : points) {
    const auto match = yard().findPlane(pointInMap(scene.state(), point.p_lidar));
    ASSERT_TRUE(match.has_value());
    worst = std::max(worst, std::abs(match->plane.normal.dot(
                                pointInMap(scene.state(), point.p_lidar) - match->plane.point)));
  }
  EXPECT_LT(worst, 0.01);
}

TEST(HeadCalibrator, ACorrectRigStaysAtItsNominalMounts) {
  const std::vector<HeadMount> nominal = nominalHeads();
  HeadCalibrator calibrator({}, nominal);
  HeadCalibrationScene scene;
  calibrate(calibrator, scene, {nominal[0].T_base_head, nominal[1].T_base_head}, 100);
  for (const HeadCorrection& c : calibrator.corrections()) EXPECT_LT(c.rotation.norm(), 1e-4);
}

TEST(HeadCalibrator, AHeadKnockedFarOutIsNotTakenAsCalibration) {
  const std::vector<HeadMount> nominal = nominalHeads();
  HeadCalibrator calibrator({}, nominal);
  HeadCalibrationScene scene;
  // 0.1 rad (6 deg): far beyond a build tolerance (and the 0.3 m gate keeps most points out).
  calibrate(calibrator, scene,
            {nominal[0].T_base_head,
             perturbed(nominal[1].T_base_head, {0.0, 0.1, 0.0}, Eigen::Vector3d::Zero())},
            100);
  EXPECT_LE(calibrator.corrections()[1].rotation.norm(), HeadCalibrationParams{}.max_rotation);
}

TEST(HeadCalibrator, OneHeadOrDisabledDoesNothing) {
  std::vector<HeadMount> one = nominalHeads();
  one.pop_back();
  EXPECT_FALSE(HeadCalibrator({}, one).active());
  HeadCalibrationParams off;
  off.enabled = false;
  HeadCalibrator disabled(off, nominalHeads());
  EXPECT_FALSE(disabled.active());
  HeadCalibrationScene scene;
  std::vector<TimedPoint> points =
      scene.sweep({nominalHeads()[0].T_base_head, nominalHeads()[1].T_base_head});
  const std::vector<TimedPoint> before = points;
  disabled.correct(points);
  EXPECT_EQ(points[7].p_lidar, before[7].p_lidar);
}

TEST(HeadCalibrator, RingsMapToTheirHeads) {
  HeadCalibrator calibrator({}, nominalHeads());
  EXPECT_EQ(calibrator.headOf(0), 0);
  EXPECT_EQ(calibrator.headOf(15), 0);
  EXPECT_EQ(calibrator.headOf(16), 1);
  EXPECT_EQ(calibrator.headOf(31), 1);
  EXPECT_EQ(calibrator.headOf(32), -1);
}

TEST(HeadCalibrator, BadParametersAreRefused) {
  HeadCalibrationParams params;
  params.forgetting = 1.5;
  EXPECT_THROW(HeadCalibrator(params, nominalHeads()), std::invalid_argument);
  params = {};
  params.period_sweeps = 0;
  EXPECT_THROW(HeadCalibrator(params, nominalHeads()), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::core
