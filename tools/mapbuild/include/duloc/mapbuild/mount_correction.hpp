// A small correction of a sensor's mount, in the sensor's own frame, as the simulator's build
// tolerance draws it (tools/sim/REALISM.md): T_base_head = T_base_head_nominal * T_correction with
// T_correction = (Exp(rotation), translation), so p_nominal = Exp(rotation) p_head + translation.
// The head calibration estimates one per LiDAR head; this file holds its algebra.
#pragma once

#include <Eigen/Geometry>

namespace duloc::mapbuild {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using RowVector6d = Eigen::Matrix<double, 1, 6>;

struct MountCorrection {
  Eigen::Vector3d rotation_rad =
      Eigen::Vector3d::Zero();  ///< rotation vector in the head frame [rad]
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();  ///< in the nominal head frame [m]

  Eigen::Matrix3d rotation() const;
  Eigen::Isometry3d transform() const;  ///< T_nominal_head
  /// T_base_head of the corrected mount.
  Eigen::Isometry3d applyTo(const Eigen::Isometry3d& T_base_head_nominal) const {
    return T_base_head_nominal * transform();
  }
  /// The correction moved by `delta` = (dtheta, dt): Exp(rotation) <- Exp(rotation) Exp(dtheta)
  /// (a right perturbation, as the core's SO(3) helpers use), translation <- translation + dt.
  MountCorrection plus(const Vector6d& delta) const;
};

/// d r / d (dtheta, dt) of the point-to-plane residual r = n . (T_map_nominal (Exp(theta) p + t) -
/// c) of a head point p (perturbed as MountCorrection::plus), given the plane normal in the nominal
/// head frame, n_nominal = R_map_nominal^T n, and R = Exp(theta):
///   d r / d dtheta = -n_nominal^T R [p]x = (p x R^T n_nominal)^T,   d r / d dt = n_nominal^T.
RowVector6d mountJacobian(const Eigen::Vector3d& normal_nominal, const Eigen::Vector3d& p_head,
                          const Eigen::Matrix3d& R);

}  // namespace duloc::mapbuild
