// The map server's manifest as both sides hold it in memory: which tiles of which map exist, at
// which version, with which size and hash. The wire form is duloc::msg::TileManifest
// (catalog_msgs.hpp converts); the file form is the tile store's manifest.json.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace duloc::map_tiles {

struct TileCatalogEntry {
  std::string name;              ///< "t_+0003_-0002"
  std::int32_t ix = 0;           ///< grid column
  std::int32_t iy = 0;           ///< grid row
  double min_x_m = 0.0;          ///< [m] cell bounds in `map`
  double min_y_m = 0.0;          ///< [m]
  double max_x_m = 0.0;          ///< [m] exclusive
  double max_y_m = 0.0;          ///< [m] exclusive
  std::uint64_t version = 0;     ///< tile version, starts at 1
  std::uint64_t size_bytes = 0;  ///< [bytes] tile file size
  std::string sha256;            ///< hex SHA-256 of the tile file
};

struct TileCatalog {
  std::string map_id;
  std::uint64_t manifest_version = 0;
  double tile_size_m = 0.0;  ///< [m]
  std::string server_id;     ///< which server instance published it (empty when read from disk)
  std::vector<TileCatalogEntry> tiles;  ///< sorted by name

  /// nullptr when no tile of that name is listed.
  const TileCatalogEntry* find(const std::string& name) const;

  /// Names of the tiles whose cell intersects the disc (x, y, radius) in `map`, nearest first.
  std::vector<std::string> namesWithin(double x_map, double y_map, double radius_m) const;
};

/// Squared distance [m^2] from (x, y) to the cell of `entry` (0 inside it).
double squaredDistanceToCell(const TileCatalogEntry& entry, double x_map, double y_map);

/// Sorts the entries by name so that find() can bisect.
void sortEntries(TileCatalog& catalog);

}  // namespace duloc::map_tiles
