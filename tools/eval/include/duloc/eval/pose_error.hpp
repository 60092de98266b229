// The error of one estimate pose against the ground truth at the same stamp: translation,
// its split into the vehicle's lateral and longitudinal directions, and yaw (paper Table I).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "duloc/common/time.hpp"
#include "duloc/eval/association.hpp"

namespace duloc::eval {

struct PoseError {
  StampNs stamp = 0;
  /// ||p_est - p_gt||, evo's APE translation part [m].
  double translation_m = 0.0;
  /// ||(p_est - p_gt).xy|| in the map frame [m].
  double horizontal_m = 0.0;
  /// |(p_est - p_gt).z| in the map frame [m].
  double vertical_m = 0.0;
  /// (p_est - p_gt) on the ground-truth heading (cos yaw_gt, sin yaw_gt, 0); forward positive [m].
  double longitudinal_m = 0.0;
  /// (p_est - p_gt) on the heading's left normal (-sin yaw_gt, cos yaw_gt, 0); left positive [m].
  double lateral_m = 0.0;
  /// yaw_est - yaw_gt wrapped to [-pi, pi) [rad].
  double yaw_rad = 0.0;
};

/// Yaw of the body x axis in the map's x-y plane: atan2(R(1,0), R(0,0)) [rad].
double yawOf(const Eigen::Quaterniond& q_map_imu);

/// `angle_rad` wrapped to [-pi, pi).
double wrapAngle(double angle_rad);

PoseError poseError(const PosePair& pair);

std::vector<PoseError> poseErrors(const std::vector<PosePair>& pairs);

}  // namespace duloc::eval
