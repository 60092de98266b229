// T_map_frame at a point's time: the reference poses (T_map_imu) interpolated and moved into
// another frame. Firing cycles share one time, so consecutive points mostly reuse the last
// interpolated pose.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "duloc/common/trajectory.hpp"

namespace duloc::mapbuild {

class PoseCache {
 public:
  /// Poses T_left * T_map_imu(t) * T_imu_frame; `T_map_imu` must outlive the cache.
  PoseCache(const Trajectory& T_map_imu, const Eigen::Isometry3d& T_imu_frame, StampNs max_gap_ns,
            const Eigen::Isometry3d& T_left = Eigen::Isometry3d::Identity())
      : T_map_imu_(T_map_imu),
        T_imu_frame_(T_imu_frame),
        T_left_(T_left),
        max_gap_ns_(max_gap_ns) {}

  /// The pose at `stamp`, or nullptr where the reference poses do not cover it (a gap over
  /// max_gap_ns, or outside them). Valid until the next call.
  const Eigen::Isometry3d* at(StampNs stamp) {
    if (valid_ && stamp == stamp_) return found_ ? &T_map_frame_ : nullptr;
    valid_ = true;
    stamp_ = stamp;
    const std::optional<StampedPose> pose = T_map_imu_.interpolate(stamp, max_gap_ns_);
    found_ = pose.has_value();
    if (found_) T_map_frame_ = T_left_ * pose->transform() * T_imu_frame_;
    return found_ ? &T_map_frame_ : nullptr;
  }

 private:
  const Trajectory& T_map_imu_;
  Eigen::Isometry3d T_imu_frame_;
  Eigen::Isometry3d T_left_;
  StampNs max_gap_ns_;
  bool valid_ = false;
  bool found_ = false;
  StampNs stamp_ = 0;
  Eigen::Isometry3d T_map_frame_ = Eigen::Isometry3d::Identity();
};

}  // namespace duloc::mapbuild
