// IMU readings as measurements of the filter state (paper eqs. (8)-(12)).
#include "duloc/core/imu_measurement.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <vector>

namespace duloc::core {

Eigen::Matrix<double, 6, 1> imuResidual(const State& x, const Eigen::Vector3d& w_m, const Eigen::Vector3d& a_m) {
  Eigen::Matrix<double, 6, 1> r;
  r.head<3>() = w_m - (x.w_imu + x.b_w);
  r.tail<3>() = a_m - (x.a_imu + x.b_a);
  return r;
}

Eigen::Matrix<double, 6, ErrorIndex::kDim> imuJacobian() {
  Eigen::Matrix<double, 6, ErrorIndex::kDim> H = Eigen::Matrix<double, 6, ErrorIndex::kDim>::Zero();
  H.block<3, 3>(0, ErrorIndex::kAngularVelocity).setIdentity();
  H.block<3, 3>(0, ErrorIndex::kGyroBias).setIdentity();
  H.block<3, 3>(3, ErrorIndex::kAcceleration).setIdentity();
  H.block<3, 3>(3, ErrorIndex::kAccelBias).setIdentity();
  return H;
}

ImuUpdateResult updateWithImu(State& x, ErrorMatrix& P, const Eigen::Vector3d& w_m, const Eigen::Vector3d& a_m,
                              const ImuMeasurementParams& params) {
  std::vector<int> rows;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(w_m(k)) < params.gyro_saturation) rows.push_back(k);
  }
  for (int k = 0; k < 3; ++k) {
    if (std::abs(a_m(k)) < params.accel_saturation) rows.push_back(3 + k);
  }
  ImuUpdateResult result;
  result.axes_used = static_cast<int>(rows.size());
  if (rows.empty()) return result;
  const auto m = static_cast<Eigen::Index>(rows.size());
  const Eigen::Matrix<double, 6, 1> r_full = imuResidual(x, w_m, a_m);
  const Eigen::Matrix<double, 6, ErrorIndex::kDim> H_full = imuJacobian();
  Eigen::VectorXd r(m);
  Eigen::MatrixXd H(m, ErrorIndex::kDim);
  Eigen::VectorXd noise_var(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const int row = rows[static_cast<std::size_t>(i)];
    r(i) = r_full(row);
    H.row(i) = H_full.row(row);
    const double sigma = row < 3 ? params.gyro_noise : params.accel_noise;
    noise_var(i) = sigma * sigma;
  }
  const Eigen::MatrixXd PHt = P * H.transpose();
  Eigen::MatrixXd S = H * PHt;
  S.diagonal() += noise_var;
  const Eigen::LDLT<Eigen::MatrixXd> S_ldlt(S);
  result.normalized_innovation = r.dot(S_ldlt.solve(r));
  if (result.normalized_innovation > params.chi2_gate) {
    result.rejected = true;
    return result;
  }
  const Eigen::MatrixXd K = PHt * S_ldlt.solve(Eigen::MatrixXd::Identity(m, m));
  const ErrorVector dx = K * r;
  x = x.boxplus(dx);
  // Joseph form keeps P symmetric positive definite with the reduced measurement.
  const ErrorMatrix I_KH = ErrorMatrix::Identity() - K * H;
  P = I_KH * P * I_KH.transpose() + K * noise_var.asDiagonal() * K.transpose();
  P = 0.5 * (P + P.transpose());
  return result;
}

}  // namespace duloc::core
