// A raw sweep made ready for the update: finite points in the usable range, thinned to one point
// per voxel (the point nearest the voxel's centre keeps its own capture time for deskewing).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "duloc/common/sensor_data.hpp"

namespace duloc::core {

struct PreprocessParams {
  double min_range = 2.0;    ///< [m] nearer returns (the own vehicle's fittings, rain) are dropped
  double max_range = 100.0;  ///< [m]
  double voxel_size = 1.3;   ///< [m] one point per voxel of this edge (the smallest edge used)
  /// Soft point budget of a thinned sweep: above it the voxel edge grows for the next sweeps (dense
  /// scenery costs no more than the budget), back down to voxel_size when the scene thins out.
  /// 0: no budget, always voxel_size.
  std::size_t max_points = 1600;
  double max_voxel_size = 2.6;  ///< [m] the budget never coarsens the voxels beyond this
};

/// A point of the thinned sweep, still in the `lidar` frame at its own capture time.
struct TimedPoint {
  Eigen::Vector3d p_lidar = Eigen::Vector3d::Zero();  ///< [m]
  double time = 0.0;                                  ///< [s] after the sweep stamp
  std::uint16_t ring = 0;  ///< the point's laser in the fused sweep (which head took it: HeadMount)
};

struct PreprocessedSweep {
  std::vector<TimedPoint> points;
  double end_time = 0.0;    ///< [s] after the stamp: the latest point time
  double voxel_size = 0.0;  ///< [m] thinning edge used
  std::size_t input_points = 0;
  std::size_t non_finite = 0;  ///< NaN / Inf points dropped
  std::size_t out_of_range = 0;
  std::size_t bad_time = 0;  ///< point times outside [0, 0.2] s dropped
};

PreprocessedSweep preprocessSweep(const LidarSweep& sweep, const PreprocessParams& params);

/// The voxel edge [m] for the next sweep, from the edge used and the points it gave: a thinned
/// surface sweep holds ~1/edge^2 points, so the edge moves (half way, for damping) towards
/// sqrt(points / (0.9 budget)) times its value, within [voxel_size, max_voxel_size].
double nextVoxelSize(double used, std::size_t points, const PreprocessParams& params);

}  // namespace duloc::core
