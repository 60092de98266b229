// The local map's voxel index: block allocation and the key table's growth and backward-shift
// deletion (no tombstones, so lookups of absent keys stay short however much the map has slid).
#include "duloc/core/local_map_hash.hpp"

#include <utility>

namespace duloc::core {

void KeyTable::insert(std::uint64_t key, std::int32_t value) {
  if (2 * (size_ + 1) > entries_.size()) rehash(entries_.empty() ? 64 : 2 * entries_.size());
  std::size_t i = bucketOf(key);
  while (entries_[i].key != kEmptyKey) i = (i + 1) & mask_;
  entries_[i] = Entry{key, value};
  ++size_;
}

bool KeyTable::erase(std::uint64_t key) {
  if (size_ == 0) return false;
  std::size_t hole = bucketOf(key);
  while (entries_[hole].key != key) {
    if (entries_[hole].key == kEmptyKey) return false;
    hole = (hole + 1) & mask_;
  }
  // Pull later entries of the probe run back into the hole when their home bucket allows it.
  for (std::size_t j = (hole + 1) & mask_; entries_[j].key != kEmptyKey; j = (j + 1) & mask_) {
    const std::size_t home = bucketOf(entries_[j].key);
    const bool home_at_or_before_hole = ((j - home) & mask_) >= ((j - hole) & mask_);
    if (home_at_or_before_hole) {
      entries_[hole] = entries_[j];
      hole = j;
    }
  }
  entries_[hole] = Entry{};
  --size_;
  return true;
}

void KeyTable::clear() {
  std::vector<Entry>().swap(entries_);
  mask_ = 0;
  size_ = 0;
}

void KeyTable::rehash(std::size_t buckets) {
  std::vector<Entry> old(buckets);
  old.swap(entries_);
  mask_ = buckets - 1;
  size_ = 0;
  for (const Entry& e : old) {
    if (e.key != kEmptyKey) insert(e.key, e.value);
  }
}

void VoxelIndex::insert(const VoxelCoord& c, std::int32_t slot) {
  const std::uint64_t key = blockKey(c);
  std::int32_t b = table_.find(key);
  if (b < 0) {
    if (free_blocks_.empty()) {
      blocks_.emplace_back();
      b = static_cast<std::int32_t>(blocks_.size() - 1);
    } else {
      b = free_blocks_.back();
      free_blocks_.pop_back();
    }
    Block& fresh = blocks_[static_cast<std::size_t>(b)];
    fresh.slots.fill(kNotFound);
    fresh.used = 0;
    table_.insert(key, b);
  }
  Block& block = blocks_[static_cast<std::size_t>(b)];
  block.slots[cellOf(c)] = slot;
  ++block.used;
  ++size_;
}

bool VoxelIndex::erase(const VoxelCoord& c) {
  const std::uint64_t key = blockKey(c);
  const std::int32_t b = table_.find(key);
  if (b < 0) return false;
  Block& block = blocks_[static_cast<std::size_t>(b)];
  std::int32_t& slot = block.slots[cellOf(c)];
  if (slot == kNotFound) return false;
  slot = kNotFound;
  --size_;
  if (--block.used == 0) {
    table_.erase(key);
    free_blocks_.push_back(b);
  }
  return true;
}

void VoxelIndex::clear() {
  table_.clear();
  std::vector<Block>().swap(blocks_);
  std::vector<std::int32_t>().swap(free_blocks_);
  size_ = 0;
}

}  // namespace duloc::core
