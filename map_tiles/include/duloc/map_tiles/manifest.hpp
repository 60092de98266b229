// The store's table of contents (manifest.json): which tiles of which map exist, at which
// version, where their files are and what they hash to. Agents compare it with the tiles they
// hold to learn which are outdated.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "duloc/common/time.hpp"
#include "duloc/map_tiles/tile_id.hpp"

namespace duloc::map_tiles {

/// Version of the manifest JSON layout ("format_version" key).
constexpr int kManifestFormatVersion = 1;

struct ManifestEntry {
  TileId id;
  std::string name;              ///< tileName(id)
  std::string file;              ///< file name inside the store directory
  TileBounds bounds;             ///< [m] the grid cell
  float min_z_m = 0.0f;          ///< [m] lowest point
  float max_z_m = 0.0f;          ///< [m] highest point
  std::uint64_t version = 1;     ///< tile version (as in the tile header)
  std::uint64_t size_bytes = 0;  ///< [bytes] whole file on disk
  std::string sha256;            ///< hex SHA-256 of the whole file (what a DDS reply carries)
  std::string content_sha256;    ///< hex SHA-256 of the uncompressed payload (content identity)
  std::uint64_t point_count = 0;
  std::uint64_t plane_count = 0;
  StampNs created_ns = 0;  ///< [ns] when this tile version was written
};

struct Manifest {
  std::string map_id;
  std::uint64_t manifest_version = 0;  ///< bumped on every committed change of the store
  double tile_size_m = 50.0;           ///< [m]
  double voxel_size_m = 1.0;           ///< [m]
  StampNs updated_ns = 0;              ///< [ns] time of the last commit
  std::vector<ManifestEntry> tiles;    ///< sorted by id

  const ManifestEntry* find(const TileId& id) const;
  const ManifestEntry* find(const std::string& name) const;
  /// Ids of the tiles whose cell intersects the circle (x, y, radius) in the `map` frame.
  std::vector<TileId> tilesWithin(double x_map, double y_map, double radius_m) const;
};

/// "t_+0003_-0002.v000004.tile": the store's file of one tile version.
std::string tileFileName(const TileId& id, std::uint64_t version);

/// Pretty JSON with units in key names ("tile_size_m", "size_bytes", ...).
std::string manifestToJson(const Manifest& manifest);

/// Parses manifestToJson() output; throws TileError(kBadManifest) naming the missing or bad key
/// (`source` names the file in the message).
Manifest manifestFromJson(const std::string& json, const std::string& source = "manifest");

}  // namespace duloc::map_tiles
