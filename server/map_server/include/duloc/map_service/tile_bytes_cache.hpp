// The map server's in-memory cache of verified tile files, least recently used first out, bounded
// in bytes. Keyed by tile name and version so a hot reload never serves stale bytes.
#pragma once

#include <cstdint>
#include <list>
#include <mutex>
#include <string>
#include <unordered_map>

#include "duloc/map_tiles/tile_source.hpp"

namespace duloc::map_service {

class TileBytesCache {
 public:
  explicit TileBytesCache(std::uint64_t budget_bytes) : budget_(budget_bytes) {}

  /// nullptr when absent; marks the entry most recently used.
  map_tiles::TileBytes get(const std::string& name, std::uint64_t version);
  /// Inserts (replacing any entry of that name) and evicts until within budget; a file larger
  /// than the whole budget is not kept.
  void put(const std::string& name, std::uint64_t version, map_tiles::TileBytes bytes);

  std::uint64_t bytes() const;
  std::size_t size() const;

 private:
  struct Entry {
    std::string name;
    std::uint64_t version;
    map_tiles::TileBytes bytes;
  };
  void evictLocked();

  std::uint64_t budget_;
  std::uint64_t bytes_ = 0;
  mutable std::mutex mutex_;
  std::list<Entry> lru_;  ///< front: most recently used
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
};

}  // namespace duloc::map_service
