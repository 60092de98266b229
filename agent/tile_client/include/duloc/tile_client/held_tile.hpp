// One tile as a client holds it: verified against the manifest's SHA-256, decoded, and tagged
// with where it came from, so the agent can always say which map version it localizes against.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "duloc/map_tiles/tile.hpp"

namespace duloc::tile_client {

struct HeldTile {
  std::string name;              ///< "t_+0003_-0002"
  std::uint64_t version = 0;     ///< tile version
  std::string sha256;            ///< hex SHA-256 of the tile file, verified on arrival
  std::uint64_t file_bytes = 0;  ///< [bytes] tile file size
  std::string source;            ///< "dds:<server id>" or "dir:<path>"
  std::shared_ptr<const std::vector<std::uint8_t>> file;  ///< the file, when kept (config)
  std::shared_ptr<const map_tiles::Tile> tile;            ///< decoded points and planes

  /// [bytes] what this tile costs in memory (kept file + decoded points and planes).
  std::uint64_t memoryBytes() const;
};

/// What heldVersions() reports per tile.
struct HeldTileInfo {
  std::string name;
  std::uint64_t version = 0;
  std::string sha256;
  std::string source;
  bool outdated = false;  ///< the latest manifest lists another version (or no longer lists it)
};

}  // namespace duloc::tile_client
