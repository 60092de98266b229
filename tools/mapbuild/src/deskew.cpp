// Per-point motion compensation of a sweep.
#include "duloc/mapbuild/deskew.hpp"

#include <cmath>

#include "duloc/mapbuild/pose_cache.hpp"

namespace duloc::mapbuild {
namespace {

Eigen::Vector3d headOf(const SensorLayout& sensors, std::uint16_t ring) {
  if (sensors.p_lidar_head.empty() || sensors.rings_per_head <= 0) return Eigen::Vector3d::Zero();
  const auto head = static_cast<std::size_t>(ring / sensors.rings_per_head);
  return head < sensors.p_lidar_head.size() ? sensors.p_lidar_head[head]
                                            : sensors.p_lidar_head.back();
}

}  // namespace

DeskewedSweep deskewSweep(const LidarSweep& sweep, const Trajectory& T_map_imu,
                          const Eigen::Isometry3d& T_imu_lidar, const DeskewParams& params,
                          const Eigen::Isometry3d& T_correction) {
  DeskewedSweep out;
  out.stamp = sweep.stamp;
  const std::size_t n = sweep.points.size();
  out.p_map.reserve(n);
  out.origin_map.reserve(n);
  out.intensity.reserve(n);
  out.source_index.reserve(n);
  PoseCache poses(T_map_imu, T_imu_lidar, params.max_pose_gap_ns, T_correction);
  const double min_range_sq = params.min_range_m * params.min_range_m;
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& point = sweep.points[i];
    const Eigen::Vector3d p_lidar(point.x, point.y, point.z);
    const Eigen::Vector3d p_lidar_head = headOf(params.sensors, point.ring);
    if ((p_lidar - p_lidar_head).squaredNorm() < min_range_sq) {
      ++out.dropped_too_close;
      continue;
    }
    const Eigen::Isometry3d* T_map_lidar =
        poses.at(sweep.stamp + fromSeconds(static_cast<double>(point.time)));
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
