// Has a tile really changed? Re-tiling a map rebuilt from a new survey changes every point by
// sensor noise, so equal content hashes only catch maps rebuilt from the very same data. This
// compares the voxel planes instead: firm planes that appeared, vanished or moved, and calls the
// tile changed when they form a connected cluster the size of a real change (a container stack)
// rather than the scattered flips that noise and viewpoints cause.
#pragma once

#include <cstddef>
#include <cstdint>

#include "duloc/map_tiles/tile.hpp"

namespace duloc::map_tiles {

/// Defaults measured on two full `yard` surveys of the same world (different day seeds, INS-like
/// pose noise) against the same map with one 2-high container stack removed: noise left
/// clusters of up to ~30 voxels inside the covered area, the removed stack one of 71.
struct ChangeParams {
  double max_offset_m = 0.10;           ///< [m] centroid offset along the old normal still "same"
  double max_angle_rad = 0.1745;        ///< [rad] (10 deg) normal change still "same"
  double min_planarity = 0.5;           ///< only planes this planar take part...
  std::uint32_t min_points = 10;        ///< ...with this many points: loose planes flicker
  std::size_t min_cluster_voxels = 40;  ///< changed voxels 26-connected to call the tile changed
};

/// Throws TileError(kInvalidArgument) naming the field when a value is out of range.
void validate(const ChangeParams& params);

struct TileChange {
  std::size_t firm_old = 0;         ///< planes of the old tile that take part
  std::size_t appeared = 0;         ///< firm new planes where the old tile has no plane
  std::size_t disappeared = 0;      ///< firm old planes where the new tile has no plane
  std::size_t moved = 0;            ///< firm in both, moved or turned beyond the limits
  std::size_t largest_cluster = 0;  ///< voxels in the largest 26-connected group of the above
  bool changed = false;
};

/// Compares the planes of two versions of one tile (both sorted by voxel key, as tiles are).
TileChange compareTiles(const Tile& old_tile, const Tile& new_tile, const ChangeParams& params);

}  // namespace duloc::map_tiles
