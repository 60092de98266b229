// Prior-map occupancy bit grids (see map_occupancy.hpp).
#include "duloc/core/map_occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace duloc::core {

void MapOccupancyParams::validate() const {
  if (!(voxel_size > 0.0)) throw std::invalid_argument("map_occupancy.voxel_size: must be > 0 m");
  if (!(tile_size >= voxel_size)) throw std::invalid_argument("map_occupancy.tile_size: must be >= voxel_size");
}

MapOccupancy::MapOccupancy(const MapOccupancyParams& params) : params_(params) {
  params_.validate();
  cells_per_tile_ = static_cast<int>(std::ceil(params_.tile_size / params_.voxel_size - 1e-9));
}

std::uint64_t MapOccupancy::key(std::int32_t ix, std::int32_t iy) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) | static_cast<std::uint32_t>(iy);
}

std::optional<std::size_t> MapOccupancy::bitOf(const Grid& grid, std::int32_t ix, std::int32_t iy,
                                               const Eigen::Vector3d& p_map) const {
  const auto cx = static_cast<long>(std::floor((p_map.x() - ix * params_.tile_size) / params_.voxel_size));
  const auto cy = static_cast<long>(std::floor((p_map.y() - iy * params_.tile_size) / params_.voxel_size));
  const auto cz = static_cast<long>(std::floor((p_map.z() - grid.min_z) / params_.voxel_size));
  if (cx < 0 || cy < 0 || cx >= cells_per_tile_ || cy >= cells_per_tile_ || cz < 0 || cz >= grid.layers) {
    return std::nullopt;
  }
  return static_cast<std::size_t>((cz * cells_per_tile_ + cy) * cells_per_tile_ + cx);
}

void MapOccupancy::setTile(std::int32_t ix, std::int32_t iy, const std::vector<Eigen::Vector3f>& points_map) {
  removeTile(ix, iy);
  double min_z = std::numeric_limits<double>::infinity();
  double max_z = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3f& p : points_map) {
    min_z = std::min(min_z, static_cast<double>(p.z()));
    max_z = std::max(max_z, static_cast<double>(p.z()));
  }
  if (points_map.empty()) return;
  Grid grid;
  grid.min_z = std::floor(min_z / params_.voxel_size) * params_.voxel_size;
  grid.layers = static_cast<int>(std::floor((max_z - grid.min_z) / params_.voxel_size)) + 1;
  const auto n = static_cast<std::size_t>(cells_per_tile_) * static_cast<std::size_t>(cells_per_tile_) *
                 static_cast<std::size_t>(grid.layers);
  grid.bits.assign((n + 63) / 64, 0);
  for (const Eigen::Vector3f& p : points_map) {
    if (const auto bit = bitOf(grid, ix, iy, p.cast<double>())) grid.bits[*bit / 64] |= std::uint64_t{1} << (*bit % 64);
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
  const auto ix = static_cast<std::int32_t>(std::floor(p_map.x() / params_.tile_size));
  const auto iy = static_cast<std::int32_t>(std::floor(p_map.y() / params_.tile_size));
  const auto it = tiles_.find(key(ix, iy));
  if (it == tiles_.end()) return false;
  const Grid& grid = it->second;
  const auto bit = bitOf(grid, ix, iy, p_map);
  return bit && ((grid.bits[*bit / 64] >> (*bit % 64)) & 1U) != 0;
}

}  // namespace duloc::core
