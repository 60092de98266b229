// Prior-map occupancy bit grids (see map_occupancy.hpp).
#include "duloc/core/map_occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace duloc::core {

void MapOccupancyParams::validate() const {
  if (!(voxel_size > 0.0)) throw std::invalid_argument("map_occupancy.voxel_size: must be > 0 m");
  if (!(tile_size >= voxel_size))
    throw std::invalid_argument("map_occupancy.tile_size: must be >= voxel_size");
}

MapOccupancy::MapOccupancy(const MapOccupancyParams& params) : params_(params) {
  params_.validate();
}

std::uint64_t MapOccupancy::key(std::int32_t ix, std::int32_t iy) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
         static_cast<std::uint32_t>(iy);
}

std::optional<std::size_t> MapOccupancy::bitOf(const Grid& grid,
                                               const Eigen::Vector3d& p_map) const {
  const VoxelKey voxel = voxelKeyOf(p_map, params_.voxel_size);
  const std::int64_t cx = std::int64_t{voxel.x} - grid.first.x;
  const std::int64_t cy = std::int64_t{voxel.y} - grid.first.y;
  const std::int64_t cz = std::int64_t{voxel.z} - grid.first.z;
  if (cx < 0 || cy < 0 || cz < 0 || cx >= grid.nx || cy >= grid.ny || cz >= grid.nz)
    return std::nullopt;
  return static_cast<std::size_t>((cz * grid.ny + cy) * grid.nx + cx);
}

void MapOccupancy::setTile(std::int32_t ix, std::int32_t iy,
                           const std::vector<Eigen::Vector3f>& points_map) {
  removeTile(ix, iy);
  double min_z = std::numeric_limits<double>::infinity();
  double max_z = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3f& p : points_map) {
    min_z = std::min(min_z, static_cast<double>(p.z()));
    max_z = std::max(max_z, static_cast<double>(p.z()));
  }
  if (points_map.empty()) return;
  // From the voxel of the tile's corner to the voxel of the last coordinate before the next tile:
  // where the tile's edge cuts a voxel, that voxel is in both tiles' grids, each with its own
  // points.
  const double v = params_.voxel_size;
  const double t = params_.tile_size;
  Grid grid;
  grid.first = VoxelKey{cellIndex(ix * t, v), cellIndex(iy * t, v), cellIndex(min_z, v)};
  grid.nx = cellIndex(std::nextafter((ix + 1.0) * t, -HUGE_VAL), v) - grid.first.x + 1;
  grid.ny = cellIndex(std::nextafter((iy + 1.0) * t, -HUGE_VAL), v) - grid.first.y + 1;
  grid.nz = cellIndex(max_z, v) - grid.first.z + 1;
  const auto n = static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny) *
                 static_cast<std::size_t>(grid.nz);
  grid.bits.assign((n + 63) / 64, 0);
  for (const Eigen::Vector3f& p : points_map) {
    if (const auto bit = bitOf(grid, p.cast<double>()))
      grid.bits[*bit / 64] |= std::uint64_t{1} << (*bit % 64);
  }
  tiles_.emplace(key(ix, iy), std::move(grid));
}

void MapOccupancy::removeTile(std::int32_t ix, std::int32_t iy) { tiles_.erase(key(ix, iy)); }

std::size_t MapOccupancy::memoryBytes() const {
  std::size_t bytes = 0;
  for (const auto& [k, grid] : tiles_) bytes += grid.bits.capacity() * sizeof(std::uint64_t);
  return bytes;
}

bool MapOccupancy::occupied(const Eigen::Vector3d& p_map) const {
  const auto it = tiles_.find(
      key(cellIndex(p_map.x(), params_.tile_size), cellIndex(p_map.y(), params_.tile_size)));
  if (it == tiles_.end()) return false;
  const Grid& grid = it->second;
  const auto bit = bitOf(grid, p_map);
  return bit && ((grid.bits[*bit / 64] >> (*bit % 64)) & 1U) != 0;
}

}  // namespace duloc::core
