// Tile client -> prior map (see prior_map_feed.hpp).
#include "duloc/agent/prior_map_feed.hpp"

#include <set>

#include "duloc/localization/prior_map_tiles.hpp"
#include "duloc/map_tiles/tile_id.hpp"

namespace duloc::agent {

namespace {

core::MapOccupancyParams occupancyParams(const tile_client::TileClient& client) {
  core::MapOccupancyParams params;
  if (const auto catalog = client.catalog()) params.tile_size = catalog->tile_size_m;
  return params;
}

}  // namespace

PriorMapFeed::PriorMapFeed(tile_client::TileClient& client, core::PriorMap& prior,
                           const Logger& logger)
    : client_(client), prior_(prior), occupancy_(occupancyParams(client)), logger_(logger) {}

int PriorMapFeed::sync() {
  int changed = 0;
  std::set<std::string> held;
  for (const tile_client::HeldTileInfo& info : client_.heldVersions()) {
    held.insert(info.name);
    const auto it = loaded_.find(info.name);
    if (it != loaded_.end() && it->second == info.version) continue;
    const auto tile = client_.tile(info.name);
    if (!tile || !tile->tile) continue;  // evicted meanwhile, or kept undecoded
    const std::int32_t tag = localization::tileTag(map_tiles::parseTileName(info.name));
    prior_.setTile(tag, localization::priorPlanes(*tile->tile));
    occupancy_.setTile(tile->tile->header.id.ix, tile->tile->header.id.iy,
                       localization::tilePoints(*tile->tile));
    logger_.info("prior map: tile {} v{} ({} planes, from {}){}", info.name, tile->version,
                 tile->tile->planes.size(), tile->source,
                 it == loaded_.end() ? "" : " replaces v" + std::to_string(it->second));
    loaded_[info.name] = tile->version;
    ++changed;
  }
  for (auto it = loaded_.begin(); it != loaded_.end();) {
    if (held.count(it->first) > 0) {
      ++it;
      continue;
    }
    const map_tiles::TileId id = map_tiles::parseTileName(it->first);
    prior_.removeTile(localization::tileTag(id));
    occupancy_.removeTile(id.ix, id.iy);
    logger_.info("prior map: tile {} v{} dropped (out of range)", it->first, it->second);
    it = loaded_.erase(it);
    ++changed;
  }
  return changed;
}

TileUsage PriorMapFeed::usage() const {
  TileUsage usage;
  if (const auto catalog = client_.catalog()) {
    usage.manifest_version = catalog->manifest_version;
    usage.tile_size_m = catalog->tile_size_m;
  }
  for (const auto& [name, version] : loaded_) {
    msg::TileInUse tile;
    tile.tile_id(name);
    tile.version(version);
    usage.tiles.push_back(std::move(tile));
  }
  return usage;
}

}  // namespace duloc::agent
