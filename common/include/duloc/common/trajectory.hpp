// Stamped poses and trajectories: T_map_imu(t) sequences with interpolation on SE(3).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "duloc/common/time.hpp"

namespace duloc {

/// One pose of frame `child` in frame `parent`, e.g. T_map_imu at `stamp`.
struct StampedPose {
  StampNs stamp = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< [m]
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< unit quaternion

  Eigen::Isometry3d transform() const;
  static StampedPose fromTransform(StampNs stamp, const Eigen::Isometry3d& T);
};

/// Poses sorted by strictly increasing stamp.
class Trajectory {
 public:
  Trajectory() = default;
  /// Throws std::invalid_argument if the stamps are not strictly increasing.
  explicit Trajectory(std::vector<StampedPose> poses);

  const std::vector<StampedPose>& poses() const { return poses_; }
  bool empty() const { return poses_.empty(); }
  std::size_t size() const { return poses_.size(); }
  StampNs startStamp() const { return poses_.front().stamp; }
  StampNs endStamp() const { return poses_.back().stamp; }

  /// Linear position / slerp orientation between the two neighbours of `stamp`; nullopt
  /// outside [start, end] or where the neighbours are more than `max_gap_ns` apart.
  std::optional<StampedPose> interpolate(StampNs stamp, StampNs max_gap_ns) const;

 private:
  std::vector<StampedPose> poses_;
};

}  // namespace duloc
