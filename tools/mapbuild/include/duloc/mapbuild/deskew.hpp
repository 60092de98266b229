// Motion compensation: every point of a sweep, measured in the `lidar` frame at its own time
// (stamp + time), moved into `map` with the reference pose interpolated at that time.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "duloc/common/sensor_data.hpp"
#include "duloc/common/trajectory.hpp"

namespace duloc::mapbuild {

/// Where the rays start: the heads of the fused sweep. Ring r belongs to head r / rings_per_head.
struct SensorLayout {
  std::vector<Eigen::Vector3d>
      p_lidar_head;         ///< head positions in `lidar` [m]; empty: all at the origin
  int rings_per_head = 16;  ///< VLP-16 heads
};

struct DeskewParams {
  SensorLayout sensors;
  StampNs max_pose_gap_ns =
      100'000'000;           ///< longest gap between reference poses to interpolate over [ns]
  double min_range_m = 0.5;  ///< closer points are dropped (head self-returns) [m]
};

/// A sweep in `map`, with each point's ray origin, so that free space can be carved.
struct DeskewedSweep {
  StampNs stamp = 0;                        ///< the input sweep's stamp
  std::vector<Eigen::Vector3f> p_map;       ///< [m]
  std::vector<Eigen::Vector3f> origin_map;  ///< the point's head at the point's time [m]
  std::vector<float> intensity;
  std::vector<std::uint32_t> source_index;  ///< index of the point in the input sweep
  std::size_t dropped_no_pose = 0;          ///< points outside the reference poses
  std::size_t dropped_too_close = 0;        ///< points closer than min_range_m

  std::size_t size() const { return p_map.size(); }
};

/// p_map = T_correction * T_map_imu(stamp + time) * T_imu_lidar * p_lidar for every point.
/// `T_correction` is a rigid correction of the whole sweep in `map` (scan-to-map refinement;
/// identity otherwise). Points whose time has no reference pose are dropped and counted.
DeskewedSweep deskewSweep(const LidarSweep& sweep, const Trajectory& T_map_imu,
                          const Eigen::Isometry3d& T_imu_lidar, const DeskewParams& params,
                          const Eigen::Isometry3d& T_correction = Eigen::Isometry3d::Identity());

}  // namespace duloc::mapbuild
