// LRU of held tiles (see tile_lru.hpp) and the memory cost of a held tile.
#include "duloc/tile_client/tile_lru.hpp"

namespace duloc::tile_client {

std::uint64_t HeldTile::memoryBytes() const {
  std::uint64_t total = file ? file->size() : 0;
  if (tile) {
    total += tile->points.size() * sizeof(map_tiles::TilePoint);
    total += tile->planes.size() * sizeof(map_tiles::VoxelPlane);
  }
  return total;
}

TileLru::Ptr TileLru::get(const std::string& name) {
  const auto it = index_.find(name);
  if (it == index_.end()) return nullptr;
  order_.splice(order_.begin(), order_, it->second);
  return *it->second;
}

TileLru::Ptr TileLru::peek(const std::string& name) const {
  const auto it = index_.find(name);
  return it == index_.end() ? nullptr : *it->second;
}

void TileLru::put(Ptr tile) {
  if (!tile) return;
  erase(tile->name);
  bytes_ += tile->memoryBytes();
  order_.push_front(tile);
  index_[tile->name] = order_.begin();
}

void TileLru::erase(const std::string& name) {
  const auto it = index_.find(name);
  if (it == index_.end()) return;
  bytes_ -= (*it->second)->memoryBytes();
  order_.erase(it->second);
  index_.erase(it);
}

std::vector<std::string> TileLru::evict(std::uint64_t budget_bytes,
                                        const std::unordered_set<std::string>& keep) {
  std::vector<std::string> evicted;
  for (auto it = order_.end(); bytes_ > budget_bytes && it != order_.begin();) {
    --it;
    if (keep.count((*it)->name) > 0) continue;
    evicted.push_back((*it)->name);
    bytes_ -= (*it)->memoryBytes();
    index_.erase((*it)->name);
    it = order_.erase(it);
  }
  return evicted;
}

std::vector<TileLru::Ptr> TileLru::all() const { return {order_.begin(), order_.end()}; }

}  // namespace duloc::tile_client
