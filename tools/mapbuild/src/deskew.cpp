// Per-point motion compensation of a sweep.
#include "duloc/mapbuild/deskew.hpp"

#include <cmath>
#include <optional>

namespace duloc::mapbuild {
namespace {

/// Firing cycles share one time, so consecutive points mostly reuse the same interpolated pose.
class PoseCache {
 public:
  PoseCache(const Trajectory& T_map_imu, const Eigen::Isometry3d& T_imu_lidar, const Eigen::Isometry3d& T_correction,
            StampNs max_gap_ns)
      : T_map_imu_(T_map_imu), T_imu_lidar_(T_imu_lidar), T_correction_(T_correction), max_gap_ns_(max_gap_ns) {}

  /// T_map_lidar at `stamp`, or nullptr where the reference poses do not cover it.
  const Eigen::Isometry3d* at(StampNs stamp) {
    if (valid_ && stamp == stamp_) return found_ ? &T_map_lidar_ : nullptr;
    valid_ = true;
    stamp_ = stamp;
    const std::optional<StampedPose> pose = T_map_imu_.interpolate(stamp, max_gap_ns_);
    found_ = pose.has_value();
    if (found_) T_map_lidar_ = T_correction_ * pose->transform() * T_imu_lidar_;
    return found_ ? &T_map_lidar_ : nullptr;
  }

 private:
  const Trajectory& T_map_imu_;
  Eigen::Isometry3d T_imu_lidar_;
  Eigen::Isometry3d T_correction_;
  StampNs max_gap_ns_;
  bool valid_ = false;
  bool found_ = false;
  StampNs stamp_ = 0;
  Eigen::Isometry3d T_map_lidar_ = Eigen::Isometry3d::Identity();
};

Eigen::Vector3d headOf(const SensorLayout& sensors, std::uint16_t ring) {
  if (sensors.p_lidar_head.empty() || sensors.rings_per_head <= 0) return Eigen::Vector3d::Zero();
  const auto head = static_cast<std::size_t>(ring / sensors.rings_per_head);
  return head < sensors.p_lidar_head.size() ? sensors.p_lidar_head[head] : sensors.p_lidar_head.back();
}

}  // namespace

DeskewedSweep deskewSweep(const LidarSweep& sweep, const Trajectory& T_map_imu, const Eigen::Isometry3d& T_imu_lidar,
                          const DeskewParams& params, const Eigen::Isometry3d& T_correction) {
  DeskewedSweep out;
  out.stamp = sweep.stamp;
  const std::size_t n = sweep.points.size();
  out.p_map.reserve(n);
  out.origin_map.reserve(n);
  out.intensity.reserve(n);
  out.source_index.reserve(n);
  PoseCache poses(T_map_imu, T_imu_lidar, T_correction, params.max_pose_gap_ns);
  const double min_range_sq = params.min_range_m * params.min_range_m;
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& point = sweep.points[i];
    const Eigen::Vector3d p_lidar(point.x, point.y, point.z);
    const Eigen::Vector3d p_lidar_head = headOf(params.sensors, point.ring);
    if ((p_lidar - p_lidar_head).squaredNorm() < min_range_sq) {
      ++out.dropped_too_close;
      continue;
    }
    const Eigen::Isometry3d* T_map_lidar = poses.at(sweep.stamp + fromSeconds(static_cast<double>(point.time)));
    if (T_map_lidar == nullptr) {
      ++out.dropped_no_pose;
      continue;
    }
    out.p_map.push_back((*T_map_lidar * p_lidar).cast<float>());
    out.origin_map.push_back((*T_map_lidar * p_lidar_head).cast<float>());
    out.intensity.push_back(point.intensity);
    out.source_index.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

}  // namespace duloc::mapbuild
