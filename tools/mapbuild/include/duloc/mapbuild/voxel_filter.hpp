// Voxel-grid downsampling of a whole map: one centroid (and mean intensity) per occupied voxel,
// computed with pcl::VoxelGrid chunk by chunk, so that a port-sized map at a fine leaf neither
// overflows PCL's 32-bit voxel index nor needs a PCL copy of the whole cloud.
#pragma once

#include "duloc/mapbuild/point_map.hpp"

namespace duloc::mapbuild {

struct VoxelFilterParams {
  double leaf_size_m = 0.2;  ///< voxel edge [m]
  double chunk_size_m =
      64.0;  ///< square chunks filtered one at a time, rounded to whole leaves [m]
  unsigned min_points_per_voxel = 1;  ///< voxels with fewer points are dropped [points]

  /// Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
};

/// The filtered map, chunks in (x, y) order. The input is consumed chunk by chunk (cleared).
PointMap voxelFilter(PointMap&& input, const VoxelFilterParams& params);

}  // namespace duloc::mapbuild
