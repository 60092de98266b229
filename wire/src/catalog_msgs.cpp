// Field-by-field copies between TileCatalog and duloc::msg::TileManifest.
#include "duloc/wire/catalog_msgs.hpp"

#include <array>

#include "duloc/common/enum_names.hpp"

namespace duloc::wire {

namespace {

constexpr std::array<const char*, 4> kTileStatusNames = {"OK", "NOT_FOUND", "BAD_REQUEST",
                                                         "UNAVAILABLE"};
static_assert(kTileStatusNames.size() == enumCount(msg::TILE_UNAVAILABLE));

}  // namespace

msg::TileManifest toMsg(const map_tiles::TileCatalog& catalog, std::int64_t stamp_ns) {
  msg::TileManifest out;
  out.map_id(catalog.map_id);
  out.manifest_version(catalog.manifest_version);
  out.tile_size_m(catalog.tile_size_m);
  out.stamp_ns(stamp_ns);
  out.server_id(catalog.server_id);
  out.tiles().reserve(catalog.tiles.size());
  for (const auto& entry : catalog.tiles) {
    msg::TileEntry e;
    e.tile_id(entry.name);
    e.ix(entry.ix);
    e.iy(entry.iy);
    e.min_x_m(entry.min_x_m);
    e.min_y_m(entry.min_y_m);
    e.max_x_m(entry.max_x_m);
    e.max_y_m(entry.max_y_m);
    e.version(entry.version);
    e.size_bytes(entry.size_bytes);
    e.sha256(entry.sha256);
    out.tiles().push_back(std::move(e));
  }
  return out;
}

map_tiles::TileCatalog fromMsg(const msg::TileManifest& manifest) {
  map_tiles::TileCatalog out;
  out.map_id = manifest.map_id();
  out.manifest_version = manifest.manifest_version();
  out.tile_size_m = manifest.tile_size_m();
  out.server_id = manifest.server_id();
  out.tiles.reserve(manifest.tiles().size());
  for (const auto& e : manifest.tiles()) {
    map_tiles::TileCatalogEntry entry;
    entry.name = e.tile_id();
    entry.ix = e.ix();
    entry.iy = e.iy();
    entry.min_x_m = e.min_x_m();
    entry.min_y_m = e.min_y_m();
    entry.max_x_m = e.max_x_m();
    entry.max_y_m = e.max_y_m();
    entry.version = e.version();
    entry.size_bytes = e.size_bytes();
    entry.sha256 = e.sha256();
    out.tiles.push_back(std::move(entry));
  }
  map_tiles::sortEntries(out);
  return out;
}

const char* toString(msg::TileStatus status) {
  return enumName(status, kTileStatusNames, "UNKNOWN");
}

}  // namespace duloc::wire
