// The voxel index of the local map: integer voxel coordinates packed into one 64-bit key, and an
// open-addressing hash table (linear probing, backward-shift deletion) from key to voxel slot.
// std::unordered_map allocates a node per voxel and chases a pointer per lookup; the local map
// does ~10 lookups per query point, so the table is flat and kept at most half full.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace duloc::core {

/// Integer coordinates of a voxel (floor(p / voxel_size) per axis).
struct VoxelCoord {
  std::int32_t x = 0;
  std::int32_t y = 0;
  std::int32_t z = 0;
};

/// 21 bits per axis: +-2^20 voxels, i.e. +-524 km at 0.5 m voxels.
constexpr std::int32_t kVoxelCoordLimit = 1 << 20;

/// Packs coordinates in [-kVoxelCoordLimit, kVoxelCoordLimit) into 63 bits (never kEmptyVoxelKey).
inline std::uint64_t packVoxelKey(const VoxelCoord& c) {
  constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;
  const auto ux = static_cast<std::uint64_t>(c.x + kVoxelCoordLimit) & kMask;
  const auto uy = static_cast<std::uint64_t>(c.y + kVoxelCoordLimit) & kMask;
  const auto uz = static_cast<std::uint64_t>(c.z + kVoxelCoordLimit) & kMask;
  return (ux << 42) | (uy << 21) | uz;
}

constexpr std::uint64_t kEmptyVoxelKey = ~std::uint64_t{0};

/// Key -> slot index. Slots are the caller's (the local map's voxel pool).
class VoxelHashIndex {
 public:
  static constexpr std::int32_t kNotFound = -1;

  /// The slot stored for key, or kNotFound.
  std::int32_t find(std::uint64_t key) const {
    if (size_ == 0) return kNotFound;
    for (std::size_t i = bucketOf(key);; i = (i + 1) & mask_) {
      const Entry& e = entries_[i];
      if (e.key == key) return e.slot;
      if (e.key == kEmptyVoxelKey) return kNotFound;
    }
  }

  /// Stores key -> slot; the key must not be present. Grows the table to stay at most half full.
  void insert(std::uint64_t key, std::int32_t slot);
  /// Removes key if present; returns whether it was.
  bool erase(std::uint64_t key);
  /// Removes every key and releases the table.
  void clear();

  std::size_t size() const { return size_; }
  std::size_t memoryBytes() const { return entries_.capacity() * sizeof(Entry); }

 private:
  struct Entry {
    std::uint64_t key = kEmptyVoxelKey;
    std::int32_t slot = kNotFound;
  };

  std::size_t bucketOf(std::uint64_t key) const {
    // Murmur3's finaliser: neighbouring voxels differ in low bits of one field only.
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdULL;
    key ^= key >> 33;
    return static_cast<std::size_t>(key) & mask_;
  }
  void rehash(std::size_t buckets);

  std::vector<Entry> entries_;
  std::size_t mask_ = 0;
  std::size_t size_ = 0;
};

}  // namespace duloc::core
