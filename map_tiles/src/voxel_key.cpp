// The voxel grid shared by the plane fit and the canonical point order.
#include <cmath>
#include <limits>

#include "duloc/map_tiles/plane_fit.hpp"

namespace duloc::map_tiles {
namespace {
std::int32_t voxelIndex(float coordinate, double voxel_size_m) {
  const double cell = std::floor(static_cast<double>(coordinate) / voxel_size_m);
  // Clamped so that absurd coordinates cannot overflow; such points still sort deterministically.
  constexpr double kLow = std::numeric_limits<std::int32_t>::min();
  constexpr double kHigh = std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(cell < kLow ? kLow : (cell > kHigh ? kHigh : cell));
}
}  // namespace

VoxelKey voxelKeyOf(const TilePoint& p, double voxel_size_m) {
  return VoxelKey{voxelIndex(p.x, voxel_size_m), voxelIndex(p.y, voxel_size_m),
                  voxelIndex(p.z, voxel_size_m)};
}

}  // namespace duloc::map_tiles
