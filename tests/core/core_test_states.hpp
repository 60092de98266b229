// Random filter states and steps shared by the core property tests.
#pragma once

#include <random>

#include "duloc/core/so3.hpp"
#include "duloc/core/state.hpp"

namespace duloc::core::testing {

inline State randomState(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  auto vec = [&]() { return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)); };
  State x;
  x.R_map_imu = expSO3(vec());
  x.p_map_imu = 100.0 * vec();
  x.v_map = 3.0 * vec();
  x.w_imu = 0.3 * vec();
  x.a_imu = vec() + Eigen::Vector3d(0.0, 0.0, 9.8);
  x.b_w = 0.01 * vec();
  x.b_a = 0.1 * vec();
  x.g_map = 9.80665 * (Eigen::Vector3d(0.0, 0.0, -1.0) + 0.1 * vec()).normalized();
  x.R_imu_lidar = expSO3(0.1 * vec());
  x.p_imu_lidar = vec();
  return x;
}

inline ErrorVector randomStep(std::mt19937& rng, double scale) {
  std::normal_distribution<double> normal(0.0, scale);
  ErrorVector dx;
  for (int i = 0; i < ErrorIndex::kDim; ++i) dx(i) = normal(rng);
  return dx;
}

/// A random symmetric positive definite covariance of the error state (variances 0.01-10).
inline ErrorMatrix randomCovariance(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  ErrorMatrix A;
  for (int i = 0; i < ErrorIndex::kDim; ++i) {
    for (int j = 0; j < ErrorIndex::kDim; ++j) A(i, j) = normal(rng);
  }
  return 0.1 * A * A.transpose() + 0.01 * ErrorMatrix::Identity();
}

/// Central-difference Jacobian of f: R^29 (error state at x) -> R^m (f returns an Eigen vector).
template <typename Function>
Eigen::MatrixXd numericJacobian(const State& x, Function f, double step = 1e-6) {
  const auto f0 = f(x);
  Eigen::MatrixXd J(f0.size(), ErrorIndex::kDim);
  for (int k = 0; k < ErrorIndex::kDim; ++k) {
    ErrorVector d = ErrorVector::Zero();
    d(k) = step;
    J.col(k) = (f(x.boxplus(d)) - f(x.boxplus(-d))) / (2.0 * step);
  }
  return J;
}

}  // namespace duloc::core::testing
