// SO(3) helpers for the error-state filter: hat, Exp/Log and the right Jacobians of Exp.
// Right perturbations throughout: R <- R * Exp(dtheta) (paper eq. (3), FAST-LIO's boxplus).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace duloc::core {

/// [v]x: the skew-symmetric matrix with hat(v) * u = v x u.
inline Eigen::Matrix3d hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// Exp: rotation vector [rad] -> rotation matrix.
Eigen::Matrix3d expSO3(const Eigen::Vector3d& rotation_vector);

/// Log: rotation matrix -> rotation vector [rad] with norm in [0, pi].
Eigen::Vector3d logSO3(const Eigen::Matrix3d& R);

/// Right Jacobian Jr(phi): Exp(phi + d) ~= Exp(phi) Exp(Jr(phi) d).
Eigen::Matrix3d rightJacobianSO3(const Eigen::Vector3d& phi);

/// Inverse right Jacobian: Log(Exp(phi) Exp(d)) ~= phi + Jr^-1(phi) d.
Eigen::Matrix3d rightJacobianInverseSO3(const Eigen::Vector3d& phi);

}  // namespace duloc::core
