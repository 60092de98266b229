// Where the prior map has points at all, planar or not: a dense bit grid per tile of the map's
// voxels. The planes of the prior map (PriorMap) leave out poles, fences, lamp posts and clutter
// (no plane fits them); a sweep point on such a thing is unexplained by the planes although the map
// holds it. Map-change evidence asks this grid before counting a point as a change.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "duloc/core/voxel_key.hpp"

namespace duloc::core {

struct MapOccupancyParams {
  double voxel_size = 0.5;  ///< [m] edge of the occupancy voxels
  double tile_size = 50.0;  ///< [m] edge of the tiles the grid is kept in (the map's tile grid)

  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

class MapOccupancy {
 public:
  explicit MapOccupancy(const MapOccupancyParams& params = {});

  /// Sets (or replaces) tile (ix, iy) of the tile grid from its points in `map`; points outside
  /// the tile's square are ignored.
  void setTile(std::int32_t ix, std::int32_t iy, const std::vector<Eigen::Vector3f>& points_map);
  void removeTile(std::int32_t ix, std::int32_t iy);
  std::size_t tileCount() const { return tiles_.size(); }
  /// [bytes] held by the bit grids.
  std::size_t memoryBytes() const;

  /// Whether the voxel of p_map holds a map point.
  bool occupied(const Eigen::Vector3d& p_map) const;

 private:
  /// The voxels (of the map's voxel grid, voxel_key.hpp) over the tile's square and its points'
  /// heights: `first` the lowest corner, nx x ny x nz of them.
  struct Grid {
    VoxelKey first;
    std::int32_t nx = 0;
    std::int32_t ny = 0;
    std::int32_t nz = 0;
    std::vector<std::uint64_t> bits;
  };
  static std::uint64_t key(std::int32_t ix, std::int32_t iy);
  /// The bit of p_map in the grid, or nullopt outside it.
  std::optional<std::size_t> bitOf(const Grid& grid, const Eigen::Vector3d& p_map) const;

  MapOccupancyParams params_;
  std::unordered_map<std::uint64_t, Grid> tiles_;
};

}  // namespace duloc::core
