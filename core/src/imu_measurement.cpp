// IMU readings as measurements of the filter state (paper eqs. (8)-(12)).
#include "duloc/core/imu_measurement.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace duloc::core {

Eigen::Matrix<double, 6, 1> imuResidual(const State& x, const Eigen::Vector3d& w_m,
                                        const Eigen::Vector3d& a_m) {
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

ImuSigma datasheetSigma(const ImuMeasurementParams& params) {
  ImuSigma sigma;
  sigma << Eigen::Vector3d::Constant(params.gyro_noise),
      Eigen::Vector3d::Constant(params.accel_noise);
  return sigma;
}

ImuUpdateResult updateWithImu(State& x, ErrorMatrix& P, const Eigen::Vector3d& w_m,
                              const Eigen::Vector3d& a_m, const ImuMeasurementParams& params) {
  return updateWithImu(x, P, w_m, a_m, params, datasheetSigma(params));
}

ImuUpdateResult updateWithImu(State& x, ErrorMatrix& P, const Eigen::Vector3d& w_m,
                              const Eigen::Vector3d& a_m, const ImuMeasurementParams& params,
                              const ImuSigma& sigma) {
  // At most 6 rows: fixed-capacity matrices, no heap per sample (100 Hz).
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  using RowsByState =
      Eigen::Matrix<double, Eigen::Dynamic, ErrorIndex::kDim, Eigen::RowMajor, 6, ErrorIndex::kDim>;
  using StateByRows =
      Eigen::Matrix<double, ErrorIndex::kDim, Eigen::Dynamic, 0, ErrorIndex::kDim, 6>;
  using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  int rows[6];
  int m = 0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(w_m(k)) < params.gyro_saturation) rows[m++] = k;
  }
  for (int k = 0; k < 3; ++k) {
    if (std::abs(a_m(k)) < params.accel_saturation) rows[m++] = 3 + k;
  }
  ImuUpdateResult result;
  result.axes_used = m;
  if (m == 0) return result;
  const Eigen::Matrix<double, 6, 1> r_full = imuResidual(x, w_m, a_m);
  const Eigen::Matrix<double, 6, ErrorIndex::kDim> H_full = imuJacobian();
  Rows r(m);
  RowsByState H(m, ErrorIndex::kDim);
  Rows noise_var(m);
  for (int i = 0; i < m; ++i) {
    r(i) = r_full(rows[i]);
    H.row(i) = H_full.row(rows[i]);
    noise_var(i) = sigma(rows[i]) * sigma(rows[i]);
  }
  const RowsByState HP = H * P;  // = (P H^T)^T, P symmetric
  Square S = HP * H.transpose();
  S.diagonal() += noise_var;
  const Eigen::LDLT<Square> S_ldlt(S);
  result.normalized_innovation = r.dot(S_ldlt.solve(r));
  if (result.normalized_innovation > params.chi2_gate) {
    result.rejected = true;
    return result;
  }
  const StateByRows K = HP.transpose() * S_ldlt.solve(Square::Identity(m, m));
  const ErrorVector dx = K * r;
  x = x.boxplus(dx);
  // Joseph form (keeps P symmetric positive definite with the reduced measurement), through
  // the m rows: (I - K H) P (I - K H)^T = M - (M H^T) K^T with M = P - K (H P).
  const ErrorMatrix M = P - K * HP;
  const StateByRows MHt = M * H.transpose();
  P = M - MHt * K.transpose() + K * noise_var.asDiagonal() * K.transpose();
  P = 0.5 * (P + P.transpose());
  return result;
}

}  // namespace duloc::core
