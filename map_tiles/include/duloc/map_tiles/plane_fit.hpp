// Local planes of a point set, one per cubic voxel: the precomputed part of a tile that lets an
// agent do point-to-plane matching against the prior map without a k-NN plane fit per point.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "duloc/map_tiles/tile.hpp"

namespace duloc::map_tiles {

struct PlaneFitParams {
  double voxel_size_m = 1.0;     ///< [m] voxel edge; planes are fitted per voxel
  std::uint32_t min_points = 5;  ///< voxels with fewer points get no plane
  /// Planes with a lower planarity are not stored (0 keeps every fitted voxel; the agent then
  /// filters by planarity itself).
  double min_planarity = 0.0;
};

/// Throws TileError(kInvalidArgument) naming the field when a value is out of range.
void validate(const PlaneFitParams& params);

/// Voxel key of a point on the voxel grid anchored at the map origin (core/voxel_key.hpp).
inline VoxelKey voxelKeyOf(const TilePoint& p, double voxel_size_m) {
  return core::voxelKeyOf(Eigen::Vector3f(p.x, p.y, p.z), voxel_size_m);
}

/// One plane per voxel with at least `min_points` points, sorted by voxel key.
std::vector<VoxelPlane> fitVoxelPlanes(const std::vector<TilePoint>& points,
                                       const PlaneFitParams& params);

/// The plane through `points` (at least 3); returns false when they are degenerate (all equal).
bool fitPlane(const std::vector<TilePoint>& points, VoxelPlane& plane);

}  // namespace duloc::map_tiles
