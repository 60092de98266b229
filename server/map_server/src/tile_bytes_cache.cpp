// LRU byte cache of the map server (see tile_bytes_cache.hpp).
#include "duloc/map_service/tile_bytes_cache.hpp"

#include <utility>

namespace duloc::map_service {

map_tiles::TileBytes TileBytesCache::get(const std::string& name, std::uint64_t version) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = index_.find(name);
  if (it == index_.end() || it->second->version != version) return nullptr;
  lru_.splice(lru_.begin(), lru_, it->second);
  return it->second->bytes;
}

void TileBytesCache::put(const std::string& name, std::uint64_t version,
                         map_tiles::TileBytes bytes) {
  if (!bytes) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (const auto it = index_.find(name); it != index_.end()) {
    bytes_ -= it->second->bytes->size();
    lru_.erase(it->second);
    index_.erase(it);
  }
  if (bytes->size() > budget_) return;
  bytes_ += bytes->size();
  lru_.push_front(Entry{name, version, std::move(bytes)});
  index_[name] = lru_.begin();
  evictLocked();
}

void TileBytesCache::evictLocked() {
  while (bytes_ > budget_ && !lru_.empty()) {
    bytes_ -= lru_.back().bytes->size();
    index_.erase(lru_.back().name);
    lru_.pop_back();
  }
}

std::uint64_t TileBytesCache::bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

std::size_t TileBytesCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lru_.size();
}

}  // namespace duloc::map_service
