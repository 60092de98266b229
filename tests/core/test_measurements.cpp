// The IMU measurement (eqs. (8)-(12)) and the point-to-plane measurement (eq. (6)): Jacobians
// against numeric differentiation, and the IMU update's handling of saturated axes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core_test_states.hpp"
#include "duloc/core/imu_measurement.hpp"
#include "duloc/core/point_to_plane.hpp"

namespace duloc::core {
namespace {

using testing::numericJacobian;
using testing::randomState;

TEST(ImuMeasurement, JacobianMatchesNumericDifferentiation) {
  std::mt19937 rng(3);
  const Eigen::Vector3d w_m(0.1, -0.2, 0.3);
  const Eigen::Vector3d a_m(0.5, 0.1, 9.7);
  for (int trial = 0; trial < 10; ++trial) {
    const State x = randomState(rng);
    // residual = z - h(x), so dh/ddx = -d residual / ddx
    const Eigen::MatrixXd numeric = -numericJacobian(
        x, [&](const State& y) -> Eigen::VectorXd { return imuResidual(y, w_m, a_m); });
    EXPECT_LT((imuJacobian() - numeric).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(ImuMeasurement, UpdatePullsTheStateToTheReading) {
  State x;
  ErrorMatrix P = ErrorMatrix::Identity();  // an uncertain prior: the reading dominates
  const Eigen::Vector3d w_m(0.0, 0.0, 0.2);
  const Eigen::Vector3d a_m(0.3, 0.0, 9.80665);
  const double before = imuResidual(x, w_m, a_m).norm();
  const ImuUpdateResult result = updateWithImu(x, P, w_m, a_m, ImuMeasurementParams{});
  EXPECT_EQ(result.axes_used, 6);
  EXPECT_LT(imuResidual(x, w_m, a_m).norm(), 0.2 * before);
  EXPECT_LT(P(ErrorIndex::kAngularVelocity + 2, ErrorIndex::kAngularVelocity + 2), 1.0);
}

TEST(ImuMeasurement, SaturatedAxisIsDroppedNotClipped) {
  State x;
  x.w_imu = Eigen::Vector3d(0.0, 0.0, 10.0);  // truly spinning faster than the gyro's range
  ErrorMatrix P = ErrorMatrix::Identity() * 1e-2;
  ImuMeasurementParams params;
  const Eigen::Vector3d w_m(0.0, 0.0, params.gyro_saturation);  // pinned at the range
  const Eigen::Vector3d a_m(0.0, 0.0, 9.80665);
  const double w_before = x.w_imu.z();
  const ImuUpdateResult result = updateWithImu(x, P, w_m, a_m, params);
  EXPECT_EQ(result.axes_used, 5);
  EXPECT_NEAR(x.w_imu.z(), w_before, 1e-6) << "a saturated reading must not drag w down";
}

TEST(ImuMeasurement, UpdateIsTheDenseJosephFormUpdate) {
  // The update through the measured rows must equal the textbook one with dense matrices.
  std::mt19937 rng(11);
  ImuMeasurementParams params;
  params.chi2_gate = 1e12;
  for (int trial = 0; trial < 10; ++trial) {
    State x = randomState(rng);
    ErrorMatrix P = testing::randomCovariance(rng);
    Eigen::Vector3d w_m = x.w_imu + x.b_w + Eigen::Vector3d(0.01, -0.02, 0.005) * trial;
    const Eigen::Vector3d a_m = x.a_imu + x.b_a + Eigen::Vector3d(0.1, 0.05, -0.1);
    if (trial % 3 == 1) w_m.y() = params.gyro_saturation;  // a dropped axis: 5 rows
    std::vector<int> rows;
    for (int k = 0; k < 6; ++k) {
      if (std::abs(k < 3 ? w_m(k) : a_m(k - 3)) <
          (k < 3 ? params.gyro_saturation : params.accel_saturation))
        rows.push_back(k);
    }
    const auto m = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd H(m, ErrorIndex::kDim);
    Eigen::VectorXd r(m);
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(m, m);
    for (Eigen::Index i = 0; i < m; ++i) {
      const int k = rows[static_cast<std::size_t>(i)];
      H.row(i) = imuJacobian().row(k);
      r(i) = imuResidual(x, w_m, a_m)(k);
      R(i, i) = std::pow(k < 3 ? params.gyro_noise : params.accel_noise, 2);
    }
    const Eigen::MatrixXd K = P * H.transpose() * (H * P * H.transpose() + R).inverse();
    const Eigen::MatrixXd I_KH =
        Eigen::MatrixXd::Identity(ErrorIndex::kDim, ErrorIndex::kDim) - K * H;
    const Eigen::MatrixXd P_expected = I_KH * P * I_KH.transpose() + K * R * K.transpose();
    const State x_expected = x.boxplus(K * r);
    const ImuUpdateResult result = updateWithImu(x, P, w_m, a_m, params);
    EXPECT_EQ(result.axes_used, m);
    EXPECT_LT(x.boxminus(x_expected).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT((P - P_expected).cwiseAbs().maxCoeff(), 1e-10 * P_expected.cwiseAbs().maxCoeff())
        << "trial " << trial;
  }
}

TEST(PointToPlane, JacobianMatchesNumericDifferentiation) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const State x = randomState(rng);
    const Eigen::Vector3d p_lidar(20.0 * normal(rng), 20.0 * normal(rng), 2.0 * normal(rng));
    MapPlane plane;
    plane.normal = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    plane.point = pointInMap(x, p_lidar) + 0.3 * plane.normal;
    const Eigen::MatrixXd numeric = numericJacobian(x, [&](const State& y) {
      return Eigen::Matrix<double, 1, 1>(pointToPlaneDistance(y, p_lidar, plane));
    });
    const PlaneJacobian J = pointToPlaneJacobian(x, p_lidar, plane);
    Eigen::MatrixXd full = Eigen::MatrixXd::Zero(1, ErrorIndex::kDim);
    for (int b = 0; b < 4; ++b) {
      for (int k = 0; k < 3; ++k) full(0, kPlaneJacobianBlocks[b] + k) = J(0, 3 * b + k);
    }
    EXPECT_LT((full - numeric).cwiseAbs().maxCoeff(), 1e-5) << "trial " << trial;
    EXPECT_NEAR(pointToPlaneDistance(x, p_lidar, plane), -0.3, 1e-9);
  }
}

}  // namespace
}  // namespace duloc::core
