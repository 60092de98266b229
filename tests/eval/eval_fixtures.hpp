// Analytic test motions for the evaluator tests: trajectories sampled from closed-form poses, and
// estimates derived from them with a known error.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <vector>

#include "duloc/common/angles.hpp"
#include "duloc/common/time.hpp"
#include "duloc/common/trajectory.hpp"

namespace duloc::eval::fixtures {

using Motion = std::function<StampedPose(StampNs)>;

constexpr StampNs kStartNs = 1'700'000'000LL * kNsPerSecond;
constexpr StampNs kGtPeriodNs = 20'000'000;  ///< 50 Hz ground truth
constexpr StampNs kEst100HzNs = 10'000'000;
constexpr StampNs kEst20HzNs = 50'000'000;

inline double secondsSinceStart(StampNs stamp) { return toSeconds(stamp - kStartNs); }

inline Eigen::Quaterniond yawQuaternion(double yaw_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
}

/// Constant velocity on a straight line, heading along the velocity.
inline StampedPose straightLine(StampNs stamp) {
  const Eigen::Vector3d p0(120.0, -35.0, 1.2);
  const Eigen::Vector3d v(3.0, 1.5, 0.05);  // [m/s]
  StampedPose pose;
  pose.stamp = stamp;
  pose.position = p0 + secondsSinceStart(stamp) * v;
  pose.orientation = yawQuaternion(std::atan2(v.y(), v.x()));
  return pose;
}

/// Constant speed on a circle of radius 40 m, heading along the tangent (turning left).
inline StampedPose circleArc(StampNs stamp) {
  const double radius = 40.0;  // [m]
  const double speed = 5.0;    // [m/s]
  const double angle = speed / radius * secondsSinceStart(stamp);
  StampedPose pose;
  pose.stamp = stamp;
  pose.position = Eigen::Vector3d(radius * std::sin(angle), radius * (1.0 - std::cos(angle)), 0.5);
  pose.orientation = yawQuaternion(angle);
  return pose;
}

/// Poses of `motion` at start, start + period, ... up to and including `end` if on the grid.
inline std::vector<StampedPose> samplePoses(const Motion& motion, StampNs start, StampNs end,
                                            StampNs period) {
  std::vector<StampedPose> poses;
  for (StampNs stamp = start; stamp <= end; stamp += period) poses.push_back(motion(stamp));
  return poses;
}

inline Trajectory sample(const Motion& motion, StampNs start, StampNs end, StampNs period) {
  return Trajectory(samplePoses(motion, start, end, period));
}

/// `trajectory` with every pose changed by `change`.
inline Trajectory transformed(const Trajectory& trajectory,
                              const std::function<StampedPose(const StampedPose&)>& change) {
  std::vector<StampedPose> poses;
  for (const StampedPose& pose : trajectory.poses()) poses.push_back(change(pose));
  return Trajectory(std::move(poses));
}

/// `trajectory` without the poses whose stamps satisfy `drop`.
inline Trajectory without(const Trajectory& trajectory, const std::function<bool(StampNs)>& drop) {
  std::vector<StampedPose> poses;
  for (const StampedPose& pose : trajectory.poses()) {
    if (!drop(pose.stamp)) poses.push_back(pose);
  }
  return Trajectory(std::move(poses));
}

inline double yawOfPose(const StampedPose& pose) {
  const Eigen::Matrix3d R = pose.orientation.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

}  // namespace duloc::eval::fixtures
