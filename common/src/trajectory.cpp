// Trajectory storage and SE(3) interpolation.
#include "duloc/common/trajectory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace duloc {

Eigen::Isometry3d StampedPose::transform() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = orientation.normalized().toRotationMatrix();
  T.translation() = position;
  return T;
}

StampedPose StampedPose::fromTransform(StampNs stamp, const Eigen::Isometry3d& T) {
  StampedPose pose;
  pose.stamp = stamp;
  pose.position = T.translation();
  pose.orientation = Eigen::Quaterniond(T.rotation()).normalized();
  return pose;
}

Trajectory::Trajectory(std::vector<StampedPose> poses) : poses_(std::move(poses)) {
  for (std::size_t i = 1; i < poses_.size(); ++i) {
    if (poses_[i].stamp <= poses_[i - 1].stamp) {
      throw std::invalid_argument(
          fmt::format("trajectory stamps must increase strictly: pose {} at {} s follows {} s", i,
                      formatSeconds(poses_[i].stamp), formatSeconds(poses_[i - 1].stamp)));
    }
  }
}

std::optional<StampedPose> Trajectory::interpolate(StampNs stamp, StampNs max_gap_ns) const {
  if (poses_.empty() || stamp < poses_.front().stamp || stamp > poses_.back().stamp) {
    return std::nullopt;
  }
  const auto after =
      std::lower_bound(poses_.begin(), poses_.end(), stamp,
                       [](const StampedPose& pose, StampNs t) { return pose.stamp < t; });
  if (after->stamp == stamp) return *after;
  const auto before = std::prev(after);
  if (after->stamp - before->stamp > max_gap_ns) return std::nullopt;
  const double s = static_cast<double>(stamp - before->stamp) /
                   static_cast<double>(after->stamp - before->stamp);
  StampedPose result;
  result.stamp = stamp;
  result.position = (1.0 - s) * before->position + s * after->position;
  result.orientation = before->orientation.slerp(s, after->orientation).normalized();
  return result;
}

}  // namespace duloc
