// A vehicle's true rig: its IMU and LiDAR heads sit where the drawing says, within the mounting
// tolerance of a real build. The nominal rig is what the user knows (vehicle.yaml, /tf_static);
// the true rig is what the simulator senses with and scores against (world.json only).
//
// Each mount error is a small rigid motion applied in the sensor's own frame,
//   T_lidar_sensor_true = T_lidar_sensor_nominal * Exp(dtheta, dp),  dtheta, dp ~ N(0, sigma^2 I3),
// with Exp the SE(3) map taken as (R = Exp_SO3(dtheta), p = dp): a rotation vector and a
// translation, per axis independent (docs: tools/sim/REALISM.md, "calibration").
#pragma once

#include <Eigen/Geometry>
#include <cstdint>

#include "duloc/common/angles.hpp"
#include "duloc/sim/vehicle_rig.hpp"

namespace duloc::sim {

/// 1-sigma mount tolerances per axis. Defaults: a rig mounted from drawings and checked with a
/// tape and a level, the figures of issue 12 (a vehicle build, not a calibration).
struct MountTolerance {
  double imu_rotation_sigma_rad = degToRad(0.3);    ///< [rad] per axis, IMU in the body
  double imu_translation_sigma_m = 0.02;            ///< [m] per axis
  double head_rotation_sigma_rad = degToRad(0.15);  ///< [rad] per axis, each head
  double head_translation_sigma_m = 0.015;          ///< [m] per axis

  /// Throws std::invalid_argument naming the field for a negative or non-finite sigma.
  void validate() const;
};

/// The pose `T_nominal * Exp(dtheta, dp)` (rotation vector dtheta [rad], translation dp [m],
/// both in the sensor's own frame).
Eigen::Isometry3d perturbMount(const Eigen::Isometry3d& T_nominal, const Eigen::Vector3d& dtheta,
                               const Eigen::Vector3d& dp);

/// (dtheta, dp) with T_true = T_nominal * Exp(dtheta, dp): the mount error drawTrueRig drew.
struct MountError {
  Eigen::Vector3d dtheta = Eigen::Vector3d::Zero();  ///< [rad] rotation vector in the sensor frame
  Eigen::Vector3d dp = Eigen::Vector3d::Zero();      ///< [m] in the sensor frame
};
MountError mountError(const Eigen::Isometry3d& T_nominal, const Eigen::Isometry3d& T_true);

/// The nominal rig with its IMU and both head mounts perturbed by Gaussian errors of `tolerance`,
/// deterministic for `seed` (body, noise and LiDAR figures are copied unchanged).
VehicleRig drawTrueRig(const VehicleRig& nominal, const MountTolerance& tolerance,
                       std::uint64_t seed);

}  // namespace duloc::sim
