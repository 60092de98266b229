// Splits a prior map into grid tiles, fits their voxel planes and (re)writes a TileStore.
// File-format agnostic: the duloc-tiler program reads the PCD and hands the points in.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "duloc/common/logger.hpp"
#include "duloc/map_tiles/plane_fit.hpp"
#include "duloc/map_tiles/tile.hpp"
#include "duloc/map_tiles/tile_change.hpp"
#include "duloc/map_tiles/tile_codec.hpp"
#include "duloc/map_tiles/tile_id.hpp"
#include "duloc/map_tiles/tile_store.hpp"

namespace duloc::map_tiles {

/// How a re-tiling run decides that a listed tile has changed (and gets a new version).
enum class ChangeDetection {
  kContentHash,  ///< any difference in points or planes: for maps rebuilt from the same data
  kGeometric,    ///< voxel planes appeared, vanished or moved (compareTiles): for re-surveys
};

struct TilerParams {
  std::string map_id = "map";  ///< written into every tile and the manifest
  double tile_size_m = 50.0;   ///< [m] grid cell edge
  PlaneFitParams planes;       ///< voxel planes (1.0 m voxels by default)
  EncodeOptions encode;        ///< zstd level
  /// Re-tiling removes tiles of the store that the new map no longer covers.
  bool remove_missing = true;
  ChangeDetection change_detection = ChangeDetection::kContentHash;
  ChangeParams change;  ///< limits of kGeometric
};

/// Throws TileError(kInvalidArgument) naming the field when a value is out of range.
void validate(const TilerParams& params);

struct TilingReport {
  std::size_t points_in = 0;        ///< points given
  std::size_t points_dropped = 0;   ///< non-finite points skipped
  std::size_t tiles_total = 0;      ///< tiles the map covers
  std::size_t tiles_written = 0;    ///< new or changed (their version bumped)
  std::size_t tiles_unchanged = 0;  ///< content hash as before: version kept
  std::size_t tiles_similar = 0;    ///< of those, kGeometric found the same planes (old kept)
  std::size_t tiles_removed = 0;    ///< listed before, not covered any more
  std::size_t planes_total = 0;
  std::uint64_t bytes_on_disk = 0;  ///< [bytes] sum of the listed tile files
  std::uint64_t manifest_version = 0;
  double seconds = 0.0;  ///< [s] wall time of tileMap()
};

/// Called after each tile: (tiles done, tiles total).
using TilerProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Groups finite points by tile; points keep their input order within a tile.
std::map<TileId, std::vector<TilePoint>> splitIntoTiles(const std::vector<TilePoint>& points,
                                                        double tile_size_m,
                                                        std::size_t* dropped = nullptr);

/// The points of one tile: [begin, end) of a partitioned point vector.
struct TileRange {
  TileId id;
  std::size_t begin = 0;
  std::size_t end = 0;
};

/// splitIntoTiles() without a second copy of the map: drops non-finite points and reorders
/// `points` in place so that each tile's points are contiguous (order within a tile is not
/// kept; the tile's canonical order restores determinism). Ranges are sorted by tile id.
/// Extra memory: 4 bytes per point.
std::vector<TileRange> partitionByTile(std::vector<TilePoint>& points, double tile_size_m,
                                       std::size_t* dropped = nullptr);

/// Builds one tile (canonical order, planes fitted, header identity filled, version left for
/// the store to set).
Tile buildTile(const TileId& id, std::vector<TilePoint> points, const TilerParams& params,
               StampNs created_ns);

/// Tiles `points` into `store_dir` (created if missing) and commits: changed and new tiles get a
/// bumped version, unchanged ones keep theirs, the manifest version rises only if anything
/// changed. Throws TileError when the store belongs to another map id or grid.
/// Takes the map by value: pass it with std::move to tile without a copy of it.
TilingReport tileMap(std::vector<TilePoint> points, const std::string& store_dir,
                     const TilerParams& params, const Logger& logger = {},
                     const TilerProgress& progress = {});

}  // namespace duloc::map_tiles
