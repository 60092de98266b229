// z-y-x Euler angles (yaw, pitch, roll) and their kinematics: the rotation, and the body angular
// velocity and acceleration from the angles' first and second time derivatives. Vehicles on a
// port's ground pitch and roll by a few degrees, far from the pitch = +-90 deg singularity.
#pragma once

#include <Eigen/Geometry>

namespace duloc::sim {

/// R = Rz(yaw) * Ry(pitch) * Rx(roll) (also used for rates and accelerations of the angles).
struct EulerZyx {
  double yaw = 0.0;    ///< [rad]
  double pitch = 0.0;  ///< [rad], positive nose down
  double roll = 0.0;   ///< [rad], positive left side up
};

Eigen::Matrix3d rotationZyx(const EulerZyx& angles);

/// Angular velocity of the body in the body frame for angle rates `rates` [rad/s].
Eigen::Vector3d bodyRateZyx(const EulerZyx& angles, const EulerZyx& rates);

/// Time derivative of bodyRateZyx (also in the body frame) for angle accelerations [rad/s^2].
Eigen::Vector3d bodyAccelZyx(const EulerZyx& angles, const EulerZyx& rates, const EulerZyx& accels);

}  // namespace duloc::sim
