// Manifold operations of the filter state (paper eq. (3)).
#include "duloc/core/state.hpp"

#include <cmath>

#include "duloc/core/so3.hpp"

namespace duloc::core {

Eigen::Matrix<double, 3, 2> gravityTangentBasis(const Eigen::Vector3d& g) {
  const Eigen::Vector3d n = g.normalized();
  // Any vector not parallel to n seeds the basis; pick the axis least aligned with n so the basis
  // is well conditioned for every g, and deterministic for a given g.
  Eigen::Index least = 0;
  n.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d seed = Eigen::Vector3d::Unit(least);
  const Eigen::Vector3d b1 = n.cross(seed).normalized();
  const Eigen::Vector3d b2 = n.cross(b1);
  Eigen::Matrix<double, 3, 2> basis;
  basis.col(0) = b1;
  basis.col(1) = b2;
  return basis;
}

Eigen::Matrix3d gravityStepRotation(const Eigen::Vector3d& g, const Eigen::Vector2d& delta) {
  return expSO3(gravityTangentBasis(g) * delta);
}

State State::boxplus(const ErrorVector& dx) const {
  using I = ErrorIndex;
  State x = *this;
  x.R_map_imu = R_map_imu * expSO3(dx.segment<3>(I::kRotation));
  x.p_map_imu += dx.segment<3>(I::kPosition);
  x.v_map += dx.segment<3>(I::kVelocity);
  x.w_imu += dx.segment<3>(I::kAngularVelocity);
  x.a_imu += dx.segment<3>(I::kAcceleration);
  x.b_w += dx.segment<3>(I::kGyroBias);
  x.b_a += dx.segment<3>(I::kAccelBias);
  x.g_map = gravityStepRotation(g_map, dx.segment<2>(I::kGravity)) * g_map;
  x.R_imu_lidar = R_imu_lidar * expSO3(dx.segment<3>(I::kExtrinsicRotation));
  x.p_imu_lidar += dx.segment<3>(I::kExtrinsicTranslation);
  return x;
}

ErrorVector State::boxminus(const State& other) const {
  using I = ErrorIndex;
  ErrorVector dx;
  dx.segment<3>(I::kRotation) = logSO3(other.R_map_imu.transpose() * R_map_imu);
  dx.segment<3>(I::kPosition) = p_map_imu - other.p_map_imu;
  dx.segment<3>(I::kVelocity) = v_map - other.v_map;
  dx.segment<3>(I::kAngularVelocity) = w_imu - other.w_imu;
  dx.segment<3>(I::kAcceleration) = a_imu - other.a_imu;
  dx.segment<3>(I::kGyroBias) = b_w - other.b_w;
  dx.segment<3>(I::kAccelBias) = b_a - other.b_a;
  // The rotation taking other.g to g, expressed in other's tangent basis.
  const Eigen::Vector3d a = other.g_map.normalized();
  const Eigen::Vector3d b = g_map.normalized();
  const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
  const Eigen::Vector3d axis = a.cross(b);
  const Eigen::Vector3d rotation =
      axis.norm() > 1e-12 ? Eigen::Vector3d(angle * axis.normalized()) : Eigen::Vector3d::Zero();
  dx.segment<2>(I::kGravity) = gravityTangentBasis(other.g_map).transpose() * rotation;
  dx.segment<3>(I::kExtrinsicRotation) = logSO3(other.R_imu_lidar.transpose() * R_imu_lidar);
  dx.segment<3>(I::kExtrinsicTranslation) = p_imu_lidar - other.p_imu_lidar;
  return dx;
}

}  // namespace duloc::core
