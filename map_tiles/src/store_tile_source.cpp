// The tile store adapter (see store_tile_source.hpp).
#include "duloc/map_tiles/store_tile_source.hpp"

#include <system_error>
#include <utility>

#include "duloc/map_tiles/tile_error.hpp"
#include "duloc/map_tiles/tile_id.hpp"

namespace duloc::map_tiles {

namespace fs = std::filesystem;

TileCatalog toCatalog(const map_tiles::Manifest& manifest) {
  TileCatalog catalog;
  catalog.map_id = manifest.map_id;
  catalog.manifest_version = manifest.manifest_version;
  catalog.tile_size_m = manifest.tile_size_m;
  catalog.tiles.reserve(manifest.tiles.size());
  for (const auto& tile : manifest.tiles) {
    TileCatalogEntry entry;
    entry.name = tile.name.empty() ? map_tiles::tileName(tile.id) : tile.name;
    entry.ix = tile.id.ix;
    entry.iy = tile.id.iy;
    entry.min_x_m = tile.bounds.min_x;
    entry.min_y_m = tile.bounds.min_y;
    entry.max_x_m = tile.bounds.max_x;
    entry.max_y_m = tile.bounds.max_y;
    entry.version = tile.version;
    entry.size_bytes = tile.size_bytes;
    entry.sha256 = tile.sha256;
    catalog.tiles.push_back(std::move(entry));
  }
  sortEntries(catalog);
  return catalog;
}

StoreTileSource::StoreTileSource(const fs::path& dir, const Logger& logger)
    : dir_(dir), logger_(logger) {
  try {
    stamp_ = manifestStamp();
    store_ = std::make_unique<map_tiles::TileStore>(map_tiles::TileStore::open(dir, logger));
    catalog_ = toCatalog(store_->manifest());
  } catch (const std::exception& e) {
    throw TileSourceError("tile store " + dir.string() + ": " + e.what());
  }
}

StoreTileSource::Stamp StoreTileSource::manifestStamp() const {
  std::error_code ec;
  const fs::path path = dir_ / map_tiles::kManifestFileName;
  Stamp stamp;
  stamp.size = fs::file_size(path, ec);
  if (ec) return {};
  stamp.mtime = fs::last_write_time(path, ec);
  return stamp;
}

TileCatalog StoreTileSource::catalog() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return catalog_;
}

std::vector<std::uint8_t> StoreTileSource::readTile(const std::string& name,
                                                    std::uint64_t version) const {
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    const map_tiles::TileId id = map_tiles::parseTileName(name);
    const map_tiles::ManifestEntry* entry = store_->manifest().find(id);
    if (entry != nullptr && entry->version != version) {
      throw TileSourceError("version " + std::to_string(version) + " asked for, store now has " +
                            std::to_string(entry->version));
    }
    return store_->readTileBytes(id);
  } catch (const std::exception& e) {
    throw TileSourceError("tile " + name + " in " + dir_.string() + ": " + e.what());
  }
}

bool StoreTileSource::refresh() {
  const Stamp stamp = manifestStamp();
  std::lock_guard<std::mutex> lock(mutex_);
  if (stamp == stamp_) return false;
  stamp_ = stamp;  // a rejected manifest is not re-read every poll, only when it changes again
  try {
    // A fresh open rather than reload(): a bad new manifest leaves the old store in force.
    auto fresh = std::make_unique<map_tiles::TileStore>(map_tiles::TileStore::open(dir_, logger_));
    const bool changed = fresh->manifest().manifest_version != catalog_.manifest_version ||
                         fresh->manifest().map_id != catalog_.map_id;
    store_ = std::move(fresh);
    catalog_ = toCatalog(store_->manifest());
    return changed;
  } catch (const std::exception& e) {
    throw TileSourceError("tile store " + dir_.string() + ": new manifest rejected: " + e.what());
  }
}

}  // namespace duloc::map_tiles
