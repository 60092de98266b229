// The local map's voxel index: block creation and removal in the open-addressing table, with
// backward-shift deletion (no tombstones, so probes stay short however far the map has slid).
#include "duloc/core/local_map_hash.hpp"

#include <utility>

namespace duloc::core {

VoxelIndex::Block& VoxelIndex::emplaceBlock(std::uint64_t key) {
  if (2 * (blocks_ + 1) > table_.size()) rehash(table_.empty() ? 64 : 2 * table_.size());
  std::size_t i = bucketOf(key);
  while (table_[i].key != kEmptyKey) i = (i + 1) & mask_;
  Block& b = table_[i];
  b.key = key;
  b.used = 0;
  b.slots.fill(kNotFound);
  ++blocks_;
  return b;
}

void VoxelIndex::eraseBlock(std::size_t hole) {
  // Pull later entries of the probe run back into the hole when their home bucket allows it.
  for (std::size_t j = (hole + 1) & mask_; table_[j].key != kEmptyKey; j = (j + 1) & mask_) {
    const std::size_t home = bucketOf(table_[j].key);
    const bool home_at_or_before_hole = ((j - home) & mask_) >= ((j - hole) & mask_);
    if (home_at_or_before_hole) {
      table_[hole] = table_[j];
      hole = j;
    }
  }
  table_[hole].key = kEmptyKey;
  --blocks_;
}

void VoxelIndex::rehash(std::size_t buckets) {
  decltype(table_) old(buckets);
  old.swap(table_);
  mask_ = buckets - 1;
  blocks_ = 0;
  for (const Block& b : old) {
    if (b.key == kEmptyKey) continue;
    Block& moved = emplaceBlock(b.key);
    moved.used = b.used;
    moved.slots = b.slots;
  }
}

void VoxelIndex::insert(const VoxelKey& c, std::int32_t slot) {
  const std::uint64_t key = blockKey(c);
  const std::size_t i = locate(key);
  Block* b = i == kNoBucket ? &emplaceBlock(key) : &table_[i];
  b->slots[cellOf(c)] = slot;
  ++b->used;
  ++size_;
}

bool VoxelIndex::erase(const VoxelKey& c) {
  const std::uint64_t key = blockKey(c);
  const std::size_t i = locate(key);
  if (i == kNoBucket) return false;
  Block& b = table_[i];
  std::int32_t& slot = b.slots[cellOf(c)];
  if (slot == kNotFound) return false;
  slot = kNotFound;
  --size_;
  if (--b.used == 0) eraseBlock(i);
  return true;
}

void VoxelIndex::clear() {
  decltype(table_)().swap(table_);
  mask_ = 0;
  blocks_ = 0;
  size_ = 0;
}

}  // namespace duloc::core
