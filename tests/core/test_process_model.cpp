// The process model (eqs. (3)-(5)): its Jacobian against numeric differentiation in both modes,
// exact constant-acceleration kinematics, and the constant-velocity model's constant turn.
#include <gtest/gtest.h>

#include "core_test_states.hpp"
#include "duloc/core/imu_measurement.hpp"
#include "duloc/core/process_model.hpp"

namespace duloc::core {
namespace {

using testing::numericJacobian;
using testing::randomState;

class ProcessJacobian : public ::testing::TestWithParam<PropagationMode> {};

TEST_P(ProcessJacobian, MatchesNumericDifferentiation) {
  std::mt19937 rng(7);
  const PropagationMode mode = GetParam();
  for (int trial = 0; trial < 20; ++trial) {
    const State x = randomState(rng);
    const double dt = 0.01 * (trial + 1);
    const State x_next = predictState(x, dt, mode);
    const Eigen::MatrixXd numeric = numericJacobian(x, [&](const State& y) -> Eigen::VectorXd {
      return predictState(y, dt, mode).boxminus(x_next);
    });
    const ErrorMatrix F = processJacobian(x, dt, mode);
    // The a-block rows in CV mode are reset, not propagated; they feed nothing in that mode.
    Eigen::MatrixXd difference = F - numeric;
    if (mode == PropagationMode::kConstantVelocity)
      difference.middleRows<3>(ErrorIndex::kAcceleration).setZero();
    EXPECT_LT(difference.cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, numeric.cwiseAbs().maxCoeff()))
        << "trial " << trial << "\n"
        << difference;
  }
}

TEST_P(ProcessJacobian, PropagatedCovarianceIsTheDenseProduct) {
  // propagate() multiplies through F's rotation, position and velocity rows only: F must be the
  // identity below them, and F P F^T must come out as the dense product does.
  std::mt19937 rng(8);
  const PropagationMode mode = GetParam();
  ProcessNoise no_noise;
  no_noise.angular_velocity_walk = no_noise.acceleration_walk = no_noise.gyro_bias_walk = 0.0;
  no_noise.accel_bias_walk = no_noise.cv_velocity_walk = no_noise.cv_angular_velocity_walk = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    State x = randomState(rng);
    const double dt = 0.01 * (trial + 1);
    const ErrorMatrix F = processJacobian(x, dt, mode);
    EXPECT_EQ(F.bottomRows<ErrorIndex::kDim - 9>(),
              (ErrorMatrix::Identity().bottomRows<ErrorIndex::kDim - 9>()));
    if (mode != PropagationMode::kImu) continue;  // CV mode also drops correlations (tested below)
    ErrorMatrix P = testing::randomCovariance(rng);
    const ErrorMatrix expected = F * P * F.transpose();
    propagate(x, P, dt, mode, no_noise);
    EXPECT_LT((P - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff())
        << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(BothModes, ProcessJacobian,
                         ::testing::Values(PropagationMode::kImu,
                                           PropagationMode::kConstantVelocity));

TEST(ProcessModel, ConstantSpecificForceIsExactKinematics) {
  State x;
  x.g_map = Eigen::Vector3d(0.0, 0.0, -9.80665);
  x.a_imu = Eigen::Vector3d(0.5, 0.0, 9.80665);  // 0.5 m/s^2 forward, level
  x.v_map = Eigen::Vector3d(2.0, 0.0, 0.0);
  State y = x;
  for (int i = 0; i < 100; ++i) y = predictState(y, 0.01, PropagationMode::kImu);
  EXPECT_NEAR(y.p_map_imu.x(), 2.0 * 1.0 + 0.5 * 0.5 * 1.0, 1e-9);
  EXPECT_NEAR(y.v_map.x(), 2.5, 1e-12);
  EXPECT_NEAR(y.p_map_imu.z(), 0.0, 1e-9);
}

TEST(ProcessModel, ConstantVelocityModelDrivesAConstantTurn) {
  State x;
  x.v_map = Eigen::Vector3d(5.0, 0.0, 0.0);   // 5 m/s forward, heading +x
  x.w_imu = Eigen::Vector3d(0.0, 0.0, 0.25);  // 0.25 rad/s left: radius 20 m
  const double radius = 5.0 / 0.25;
  State y = x;
  const double period = 2.0 * M_PI / 0.25;
  const int steps = static_cast<int>(std::round(period / 0.01));
  double worst = 0.0;
  for (int i = 1; i <= steps; ++i) {
    y = predictState(y, period / steps, PropagationMode::kConstantVelocity);
    const double distance_to_centre = (y.p_map_imu - Eigen::Vector3d(0.0, radius, 0.0)).norm();
    worst = std::max(worst, std::abs(distance_to_centre - radius));
  }
  EXPECT_LT(worst, 0.01) << "not on the 20 m circle";
  EXPECT_NEAR((y.p_map_imu - x.p_map_imu).norm(), 0.0, 0.05) << "did not close the circle";
  EXPECT_NEAR(y.v_map.norm(), 5.0, 1e-3);
  EXPECT_NEAR((y.R_map_imu.transpose() * y.v_map - Eigen::Vector3d(5.0, 0.0, 0.0)).norm(), 0.0,
              1e-3)
      << "velocity must stay constant in the body frame";
}

TEST(ProcessModel, CovarianceGrowsFasterWithoutImu) {
  State x;
  ErrorMatrix P_imu = ErrorMatrix::Identity() * 1e-4;
  ErrorMatrix P_cv = P_imu;
  State x_imu = x;
  State x_cv = x;
  const ProcessNoise noise;
  for (int i = 0; i < 50; ++i) {
    propagate(x_imu, P_imu, 0.01, PropagationMode::kImu, noise);
    // With an IMU, every sample is a measurement of w and a (eqs. (10)-(11)).
    updateWithImu(x_imu, P_imu, x_imu.w_imu + x_imu.b_w, x_imu.a_imu + x_imu.b_a,
                  ImuMeasurementParams{});
    propagate(x_cv, P_cv, 0.01, PropagationMode::kConstantVelocity, noise);
  }
  const double velocity_cv = P_cv.block<3, 3>(ErrorIndex::kVelocity, ErrorIndex::kVelocity).trace();
  const double velocity_imu =
      P_imu.block<3, 3>(ErrorIndex::kVelocity, ErrorIndex::kVelocity).trace();
  EXPECT_GT(velocity_cv, velocity_imu);
  const double position_cv = P_cv.block<3, 3>(ErrorIndex::kPosition, ErrorIndex::kPosition).trace();
  EXPECT_GT(position_cv, 3e-4);
  EXPECT_LT((P_cv - P_cv.transpose()).norm(), 1e-12);
}

}  // namespace
}  // namespace duloc::core
