// Integer voxel coordinates of a regular grid anchored at the `map` origin, and their hash.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace duloc::mapbuild {

struct VoxelKey {
  std::int32_t x = 0;
  std::int32_t y = 0;
  std::int32_t z = 0;

  bool operator==(const VoxelKey& other) const { return x == other.x && y == other.y && z == other.z; }
  bool operator!=(const VoxelKey& other) const { return !(*this == other); }
};

/// The voxel of edge `inverse_size` ^ -1 holding `p`: floor(p / size) per axis.
inline VoxelKey voxelKeyOf(const Eigen::Vector3f& p, float inverse_size) {
  return {static_cast<std::int32_t>(std::floor(p.x() * inverse_size)),
          static_cast<std::int32_t>(std::floor(p.y() * inverse_size)),
          static_cast<std::int32_t>(std::floor(p.z() * inverse_size))};
}

struct VoxelKeyHash {
  std::size_t operator()(const VoxelKey& key) const {
    // The usual spatial-hash primes (Teschner et al. 2003), as kiss-icp's voxel map uses.
    const auto ux = static_cast<std::uint64_t>(static_cast<std::uint32_t>(key.x));
    const auto uy = static_cast<std::uint64_t>(static_cast<std::uint32_t>(key.y));
    const auto uz = static_cast<std::uint64_t>(static_cast<std::uint32_t>(key.z));
    return static_cast<std::size_t>((ux * 73856093ULL) ^ (uy * 19349669ULL) ^ (uz * 83492791ULL));
  }
};

}  // namespace duloc::mapbuild
