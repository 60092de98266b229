// Map -> tiles: split on the grid, fit voxel planes, write changed tiles, commit the manifest.
#include "duloc/map_tiles/tiler.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>
#include <unordered_map>

#include "duloc/map_tiles/tile_error.hpp"

namespace duloc::map_tiles {

void validate(const TilerParams& params) {
  validateMapId(params.map_id);
  if (!(params.tile_size_m > 0.0) || !std::isfinite(params.tile_size_m)) {
    throw TileError(TileErrorKind::kInvalidArgument,
                    fmt::format("tiler: tile_size_m = {} must be > 0", params.tile_size_m));
  }
  validate(params.planes);
  validate(params.change);
  if (params.encode.zstd_level < 1 || params.encode.zstd_level > 19) {
    throw TileError(
        TileErrorKind::kInvalidArgument,
        fmt::format("tiler: zstd_level = {} must be in 1..19", params.encode.zstd_level));
  }
}

namespace {

// True when the store lists this tile and its planes match the new ones; an unreadable listed
// tile counts as changed, so re-tiling also repairs a damaged store.
bool similarToListed(const TileStore& store, const Tile& tile, const ChangeParams& change,
                     const Logger& logger) {
  if (store.manifest().find(tile.header.id) == nullptr) return false;
  try {
    const TileChange c = compareTiles(store.readTile(tile.header.id), tile, change);
    logger.debug("{}: {} appeared, {} vanished, {} moved of {} planes, largest cluster {}",
                 tileName(tile.header.id), c.appeared, c.disappeared, c.moved, c.firm_old,
                 c.largest_cluster);
    return !c.changed;
  } catch (const TileError& e) {
    logger.warn("rewriting {}: {}", tileName(tile.header.id), e.what());
    return false;
  }
}

}  // namespace

std::map<TileId, std::vector<TilePoint>> splitIntoTiles(const std::vector<TilePoint>& points,
                                                        double tile_size_m, std::size_t* dropped) {
  // Hash first, order once at the end: a std::map look-up per point is the slow part otherwise.
  std::unordered_map<TileId, std::vector<TilePoint>, TileIdHash> cells;
  std::size_t skipped = 0;
  for (const TilePoint& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
        !std::isfinite(p.intensity)) {
      ++skipped;
      continue;
    }
    cells[tileIdAt(p.x, p.y, tile_size_m)].push_back(p);
  }
  if (dropped != nullptr) *dropped = skipped;
  std::map<TileId, std::vector<TilePoint>> tiles;
  for (auto& [id, cell] : cells) tiles.emplace(id, std::move(cell));
  return tiles;
}

Tile buildTile(const TileId& id, std::vector<TilePoint> points, const TilerParams& params,
               StampNs created_ns) {
  Tile tile;
  TileHeader& h = tile.header;
  h.map_id = params.map_id;
  h.id = id;
  h.tile_size_m = params.tile_size_m;
  h.voxel_size_m = params.planes.voxel_size_m;
  h.created_ns = created_ns;
  tile.points = std::move(points);
  canonicalize(tile);  // first: the plane fit then finds the points in voxel order
  tile.planes = fitVoxelPlanes(tile.points, params.planes);
  return tile;
}

TilingReport tileMap(std::vector<TilePoint> points, const std::string& store_dir,
                     const TilerParams& params, const Logger& logger,
                     const TilerProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  validate(params);
  TilingReport report;
  report.points_in = points.size();
  std::error_code ec;
  std::filesystem::create_directories(store_dir, ec);
  if (ec) throw TileError(TileErrorKind::kIo, store_dir + ": " + ec.message());
  const StoreWriteLock lock(store_dir);  // before reading the manifest the new one replaces
  TileStore store = TileStore::openOrCreate(store_dir, params.map_id, params.tile_size_m,
                                            params.planes.voxel_size_m, logger);
  const std::vector<TileRange> ranges =
      partitionByTile(points, params.tile_size_m, &report.points_dropped);
  report.tiles_total = ranges.size();
  std::set<TileId> covered;
  for (const TileRange& r : ranges) {
    const auto first = points.begin() + static_cast<std::ptrdiff_t>(r.begin);
    const auto last = points.begin() + static_cast<std::ptrdiff_t>(r.end);
    Tile tile = buildTile(r.id, std::vector<TilePoint>(first, last), params, 0);
    report.planes_total += tile.planes.size();
    if (params.change_detection == ChangeDetection::kGeometric &&
        similarToListed(store, tile, params.change, logger)) {
      ++report.tiles_unchanged;
      ++report.tiles_similar;
    } else if (store.putTile(std::move(tile), params.encode)) {
      ++report.tiles_written;
    } else {
      ++report.tiles_unchanged;
    }
    covered.insert(r.id);
    if (progress) progress(covered.size(), ranges.size());
  }
  if (params.remove_missing) {
    std::vector<TileId> gone;
    for (const ManifestEntry& e : store.manifest().tiles) {
      if (covered.count(e.id) == 0) gone.push_back(e.id);
    }
    for (const TileId& id : gone) store.removeTile(id);
    report.tiles_removed = gone.size();
  }
  report.manifest_version = store.commit();
  for (const ManifestEntry& e : store.manifest().tiles) report.bytes_on_disk += e.size_bytes;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  logger.info("{} tiles: {} written, {} unchanged, {} removed; manifest v{}", report.tiles_total,
              report.tiles_written, report.tiles_unchanged, report.tiles_removed,
              report.manifest_version);
  return report;
}

}  // namespace duloc::map_tiles
