// Where the map server gets its manifest and tile files from. The DDS side sees only this
// interface; StoreTileSource adapts the directory tile store, tests can supply their own.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "duloc/map_tiles/tile_catalog.hpp"

namespace duloc::map_tiles {

/// A listed tile could not be read or failed its size or hash check.
class TileSourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using TileBytes = std::shared_ptr<const std::vector<std::uint8_t>>;

class TileSource {
 public:
  virtual ~TileSource() = default;

  /// The current manifest.
  virtual TileCatalog catalog() const = 0;

  /// The file bytes of version `version` of a tile listed in catalog(), checked against its size
  /// and SHA-256. Throws TileSourceError naming the tile when it cannot be read, is corrupt, or
  /// is no longer at that version (the store changed meanwhile). Thread-safe w.r.t. refresh().
  virtual std::vector<std::uint8_t> readTile(const std::string& name,
                                             std::uint64_t version) const = 0;

  /// Looks for a changed store (e.g. re-tiled under a running server); true when catalog()
  /// now returns another manifest version. Throws TileSourceError when the new manifest is bad
  /// (the previous one stays in force).
  virtual bool refresh() = 0;
};

}  // namespace duloc::map_tiles
