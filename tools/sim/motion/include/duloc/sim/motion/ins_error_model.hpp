// What a survey INS (or an RTK reference) reports for the true IMU pose: the common face of the
// ideal INS (ins_noise.hpp) and the port's RTK-INS (rtk_ins_model.hpp), so a simulated vehicle
// carries either one.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "duloc/common/angles.hpp"
#include "duloc/common/trajectory.hpp"

namespace duloc::sim {

/// Exp of a small attitude error (a rotation vector [rad]) as a quaternion.
inline Eigen::Quaterniond attitudeError(const Eigen::Vector3d& dtheta) {
  const double angle = dtheta.norm();
  return angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle))
                     : Eigen::Quaterniond::Identity();
}

class InsErrorModel {
 public:
  virtual ~InsErrorModel() = default;
  /// The reported T_map_imu for the true one; poses come in stamp order. `structure_distance_m`
  /// is the horizontal distance to the nearest stack or crane (multipath and shading).
  virtual StampedPose measure(const StampedPose& T_map_imu_true, double structure_distance_m) = 0;
  /// False while the receiver has no RTK fix (after the last measure()); an INS bridges it.
  virtual bool hasFix() const { return true; }
  /// What the device says of itself, 1 sigma: x y z [m], roll pitch yaw [rad] (nominal, not the
  /// truth).
  virtual std::array<double, 6> reportedSigma() const = 0;
};

}  // namespace duloc::sim
