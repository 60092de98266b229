// The voxel index of the local map: voxel coordinates -> voxel slot, as a hash of 4 x 4 x 4 voxel
// blocks, each a flat array of 64 slots stored in the table itself. A 5-NN query looks at up to
// ~30 neighbouring voxels; in a hash of voxels each is a cache miss, in blocks most share the
// block of the home voxel, and an empty neighbour is answered from the same cache lines. Open
// addressing (linear probing, backward-shift deletion, at most half full): no node per entry, no
// pointer to chase, no tombstones.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "duloc/common/huge_page_allocator.hpp"
#include "duloc/core/voxel_key.hpp"

namespace duloc::core {

/// Coordinates must lie in [-kVoxelCoordLimit, kVoxelCoordLimit): +-524 km at 0.5 m voxels.
constexpr std::int32_t kVoxelCoordLimit = 1 << 20;

constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};

/// 21 bits per axis in 63 bits (never kEmptyKey).
inline std::uint64_t packVoxelKey(const VoxelKey& c) {
  constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;
  const auto ux = static_cast<std::uint64_t>(c.x + kVoxelCoordLimit) & kMask;
  const auto uy = static_cast<std::uint64_t>(c.y + kVoxelCoordLimit) & kMask;
  const auto uz = static_cast<std::uint64_t>(c.z + kVoxelCoordLimit) & kMask;
  return (ux << 42) | (uy << 21) | uz;
}

/// Voxel coordinates -> slot (the caller's voxel pool), in blocks of 4 x 4 x 4 voxels kept inline
/// in an open-addressing table of blocks: one probe reaches the 64 slots with no pointer between.
class VoxelIndex {
 public:
  static constexpr std::int32_t kNotFound = -1;
  static constexpr int kBlockBits = 2;  ///< 4 voxels per block edge
  static constexpr int kBlockVoxels = 1 << (3 * kBlockBits);

  /// The 64 slots of a block (kNotFound where a voxel is absent); one table entry.
  struct alignas(64) Block {
    std::uint64_t key = kEmptyKey;
    std::int32_t used = 0;
    std::array<std::int32_t, kBlockVoxels> slots;
  };

  /// Coordinates offset to be non-negative, so shifts and masks round down for negative ones too.
  static std::uint32_t biased(std::int32_t v) {
    return static_cast<std::uint32_t>(v + kVoxelCoordLimit);
  }
  /// Key of the block with (biased) block coordinates b = biased(c) >> kBlockBits.
  static std::uint64_t packBlockKey(std::uint32_t bx, std::uint32_t by, std::uint32_t bz) {
    return (std::uint64_t{bx} << 42) | (std::uint64_t{by} << 21) | std::uint64_t{bz};
  }
  /// Key of the block holding c (coordinates inside kVoxelCoordLimit).
  static std::uint64_t blockKey(const VoxelKey& c) {
    return packBlockKey(biased(c.x) >> kBlockBits, biased(c.y) >> kBlockBits,
                        biased(c.z) >> kBlockBits);
  }
  /// Position of c inside its block.
  static std::size_t cellOf(const VoxelKey& c) {
    constexpr std::uint32_t kMask = (1u << kBlockBits) - 1;
    return static_cast<std::size_t>(((biased(c.x) & kMask) << (2 * kBlockBits)) |
                                    ((biased(c.y) & kMask) << kBlockBits) | (biased(c.z) & kMask));
  }

  /// The block with this key, or nullptr. Valid until the next insert or erase.
  const Block* block(std::uint64_t block_key) const {
    const std::size_t i = locate(block_key);
    return i == kNoBucket ? nullptr : &table_[i];
  }
  std::int32_t find(const VoxelKey& c) const {
    const Block* b = block(blockKey(c));
    return b == nullptr ? kNotFound : b->slots[cellOf(c)];
  }
  /// c must not be present; slot >= 0. Grows the table to stay at most half full.
  void insert(const VoxelKey& c, std::int32_t slot);
  /// Removes c if present; returns whether it was.
  bool erase(const VoxelKey& c);
  void clear();

  std::size_t size() const { return size_; }          ///< voxels
  std::size_t blockCount() const { return blocks_; }  ///< blocks holding at least one voxel
  std::size_t memoryBytes() const { return table_.capacity() * sizeof(Block); }

 private:
  static constexpr std::size_t kNoBucket = ~std::size_t{0};

  /// The bucket holding key, or kNoBucket.
  std::size_t locate(std::uint64_t key) const {
    if (blocks_ == 0) return kNoBucket;
    for (std::size_t i = bucketOf(key);; i = (i + 1) & mask_) {
      if (table_[i].key == key) return i;
      if (table_[i].key == kEmptyKey) return kNoBucket;
    }
  }
  std::size_t bucketOf(std::uint64_t key) const {
    // Murmur3's finaliser: neighbouring blocks differ in low bits of one field only.
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdULL;
    key ^= key >> 33;
    return static_cast<std::size_t>(key) & mask_;
  }
  Block& emplaceBlock(std::uint64_t key);  ///< a new, empty block (the key must be absent)
  void eraseBlock(std::size_t bucket);     ///< backward-shift deletion
  void rehash(std::size_t buckets);

  std::vector<Block, HugePageAllocator<Block>> table_;
  std::size_t mask_ = 0;
  std::size_t blocks_ = 0;
  std::size_t size_ = 0;
};

}  // namespace duloc::core
