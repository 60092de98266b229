// Per-pose translation, lateral/longitudinal and yaw errors.
#include "duloc/eval/pose_error.hpp"

#include <cmath>

#include "duloc/common/angles.hpp"

namespace duloc::eval {
double yawOf(const Eigen::Quaterniond& q_map_imu) {
  const Eigen::Matrix3d R_map_imu = q_map_imu.normalized().toRotationMatrix();
  return std::atan2(R_map_imu(1, 0), R_map_imu(0, 0));
}

double wrapAngle(double angle_rad) {
  const double two_pi = 2.0 * kPi;
  double wrapped = angle_rad - two_pi * std::floor((angle_rad + kPi) / two_pi);
  // Rounding can land exactly on +pi; the interval is half-open.
  if (wrapped >= kPi) wrapped -= two_pi;
  return wrapped;
}

PoseError poseError(const PosePair& pair) {
  const Eigen::Vector3d e_map = pair.est.position - pair.gt.position;
  const double yaw_gt = yawOf(pair.gt.orientation);
  const Eigen::Vector2d heading(std::cos(yaw_gt), std::sin(yaw_gt));
  const Eigen::Vector2d left(-heading.y(), heading.x());
  PoseError error;
  error.stamp = pair.est.stamp;
  error.translation_m = e_map.norm();
  error.horizontal_m = e_map.head<2>().norm();
  error.vertical_m = std::abs(e_map.z());
  error.longitudinal_m = heading.dot(e_map.head<2>());
  error.lateral_m = left.dot(e_map.head<2>());
  error.yaw_rad = wrapAngle(yawOf(pair.est.orientation) - yaw_gt);
  return error;
}

std::vector<PoseError> poseErrors(const std::vector<PosePair>& pairs) {
  std::vector<PoseError> errors;
  errors.reserve(pairs.size());
  for (const PosePair& pair : pairs) errors.push_back(poseError(pair));
  return errors;
}

}  // namespace duloc::eval
