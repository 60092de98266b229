// Open-addressing voxel index: growth and backward-shift deletion (no tombstones, so lookups of
// absent keys stay short however many voxels the sliding map has evicted).
#include "duloc/core/local_map_hash.hpp"

#include <utility>

namespace duloc::core {

void VoxelHashIndex::insert(std::uint64_t key, std::int32_t slot) {
  if (2 * (size_ + 1) > entries_.size()) rehash(entries_.empty() ? 64 : 2 * entries_.size());
  std::size_t i = bucketOf(key);
  while (entries_[i].key != kEmptyVoxelKey) i = (i + 1) & mask_;
  entries_[i] = Entry{key, slot};
  ++size_;
}

bool VoxelHashIndex::erase(std::uint64_t key) {
  if (size_ == 0) return false;
  std::size_t hole = bucketOf(key);
  while (entries_[hole].key != key) {
    if (entries_[hole].key == kEmptyVoxelKey) return false;
    hole = (hole + 1) & mask_;
  }
  // Pull later entries of the probe run back into the hole when their home bucket allows it.
  for (std::size_t j = (hole + 1) & mask_; entries_[j].key != kEmptyVoxelKey; j = (j + 1) & mask_) {
    const std::size_t home = bucketOf(entries_[j].key);
    const bool home_after_hole = ((j - home) & mask_) >= ((j - hole) & mask_);
    if (home_after_hole) {
      entries_[hole] = entries_[j];
      hole = j;
    }
  }
  entries_[hole] = Entry{};
  --size_;
  return true;
}

void VoxelHashIndex::clear() {
  std::vector<Entry>().swap(entries_);
  mask_ = 0;
  size_ = 0;
}

void VoxelHashIndex::rehash(std::size_t buckets) {
  std::vector<Entry> old(buckets);
  old.swap(entries_);
  mask_ = buckets - 1;
  size_ = 0;
  for (const Entry& e : old) {
    if (e.key != kEmptyVoxelKey) insert(e.key, e.slot);
  }
}

}  // namespace duloc::core
