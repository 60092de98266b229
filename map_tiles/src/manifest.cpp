// manifest.json: writing, strict reading (a manifest names files the server will open, so a
// bad entry is refused rather than guessed at) and look-ups.
#include "duloc/map_tiles/manifest.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "duloc/map_tiles/sha256.hpp"
#include "duloc/map_tiles/tile_codec.hpp"
#include "duloc/map_tiles/tile_error.hpp"

namespace duloc::map_tiles {
namespace {

using nlohmann::json;

TileError manifestError(const std::string& source, const std::string& message) {
  return TileError(TileErrorKind::kBadManifest, source + ": " + message);
}

// Integers are range-checked before conversion: nlohmann's get<int64_t>() of 1e30 (a float
// in JSON) is an out-of-range cast, undefined behaviour the fuzzer found.
template <typename T>
bool representable(const json& value) {
  if constexpr (std::is_same_v<T, std::string>) {
    return value.is_string();
  } else if constexpr (std::is_floating_point_v<T>) {
    return value.is_number();
  } else if constexpr (std::is_unsigned_v<T>) {
    return value.is_number_unsigned() &&
           value.get<std::uint64_t>() <= std::numeric_limits<T>::max();
  } else {
    if (value.is_number_unsigned()) {
      return value.get<std::uint64_t>() <=
             static_cast<std::uint64_t>(std::numeric_limits<T>::max());
    }
    return value.is_number_integer() &&
           value.get<std::int64_t>() >= std::numeric_limits<T>::min() &&
           value.get<std::int64_t>() <= std::numeric_limits<T>::max();
  }
}

template <typename T>
T field(const json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) throw manifestError(where, fmt::format("missing key '{}'", key));
  if (!representable<T>(*it)) {
    throw manifestError(where, fmt::format("key '{}' has the wrong type or range", key));
  }
  return it->get<T>();
}

// ordered_json keeps the keys in the written order, which reads better than sorted keys.
nlohmann::ordered_json entryToJson(const ManifestEntry& e) {
  return nlohmann::ordered_json{{"name", e.name},
                                {"ix", e.id.ix},
                                {"iy", e.id.iy},
                                {"file", e.file},
                                {"bounds",
                                 {{"min_x_m", e.bounds.min_x},
                                  {"min_y_m", e.bounds.min_y},
                                  {"max_x_m", e.bounds.max_x},
                                  {"max_y_m", e.bounds.max_y}}},
                                {"min_z_m", e.min_z_m},
                                {"max_z_m", e.max_z_m},
                                {"version", e.version},
                                {"size_bytes", e.size_bytes},
                                {"sha256", e.sha256},
                                {"content_sha256", e.content_sha256},
                                {"point_count", e.point_count},
                                {"plane_count", e.plane_count},
                                {"created_ns", e.created_ns}};
}

ManifestEntry entryFromJson(const json& j, const Manifest& m, const std::string& where) {
  if (!j.is_object()) throw manifestError(where, "tile entry is not an object");
  ManifestEntry e;
  e.name = field<std::string>(j, "name", where);
  const std::string at = where + " tile '" + e.name + "'";
  e.id = TileId{field<std::int32_t>(j, "ix", at), field<std::int32_t>(j, "iy", at)};
  if (tileName(e.id) != e.name) throw manifestError(at, "name does not match ix/iy");
  e.file = field<std::string>(j, "file", at);
  e.version = field<std::uint64_t>(j, "version", at);
  if (e.version == 0) throw manifestError(at, "version 0");
  if (e.file != tileFileName(e.id, e.version)) {
    throw manifestError(at, fmt::format("file '{}' is not the tile's file name", e.file));
  }
  e.bounds = tileBounds(e.id, m.tile_size_m);  // derived: the listed bounds are for readers
  e.min_z_m = field<float>(j, "min_z_m", at);
  e.max_z_m = field<float>(j, "max_z_m", at);
  e.size_bytes = field<std::uint64_t>(j, "size_bytes", at);
  e.sha256 = field<std::string>(j, "sha256", at);
  e.content_sha256 = field<std::string>(j, "content_sha256", at);
  try {
    sha256FromHex(e.sha256);
    sha256FromHex(e.content_sha256);
  } catch (const TileError& error) {
    throw manifestError(at, error.what());
  }
  e.point_count = field<std::uint64_t>(j, "point_count", at);
  e.plane_count = field<std::uint64_t>(j, "plane_count", at);
  e.created_ns = field<std::int64_t>(j, "created_ns", at);
  return e;
}

}  // namespace

std::string tileFileName(const TileId& id, std::uint64_t version) {
  return fmt::format("{}.v{:06d}.tile", tileName(id), version);
}

const ManifestEntry* Manifest::find(const TileId& id) const {
  const auto it =
      std::lower_bound(tiles.begin(), tiles.end(), id,
                       [](const ManifestEntry& e, const TileId& k) { return e.id < k; });
  return it != tiles.end() && it->id == id ? &*it : nullptr;
}

const ManifestEntry* Manifest::find(const std::string& name) const {
  try {
    return find(parseTileName(name));
  } catch (const std::invalid_argument&) {
    return nullptr;
  }
}

std::vector<TileId> Manifest::tilesWithin(double x_map, double y_map, double radius_m) const {
  std::vector<TileId> ids;
  for (const ManifestEntry& e : tiles) {
    const double dx = std::max({e.bounds.min_x - x_map, 0.0, x_map - e.bounds.max_x});
    const double dy = std::max({e.bounds.min_y - y_map, 0.0, y_map - e.bounds.max_y});
    if (dx * dx + dy * dy <= radius_m * radius_m) ids.push_back(e.id);
  }
  return ids;
}

std::string manifestToJson(const Manifest& m) {
  nlohmann::ordered_json tiles = nlohmann::ordered_json::array();
  for (const ManifestEntry& e : m.tiles) tiles.push_back(entryToJson(e));
  const nlohmann::ordered_json j{{"format_version", kManifestFormatVersion},
                                 {"map_id", m.map_id},
                                 {"manifest_version", m.manifest_version},
                                 {"tile_size_m", m.tile_size_m},
                                 {"voxel_size_m", m.voxel_size_m},
                                 {"updated_ns", m.updated_ns},
                                 {"tile_count", m.tiles.size()},
                                 {"tiles", tiles}};
  return j.dump(1) + "\n";
}

Manifest manifestFromJson(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw manifestError(source, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw manifestError(source, "top level is not an object");
  const int format = field<int>(j, "format_version", source);
  if (format != kManifestFormatVersion) {
    throw manifestError(source, fmt::format("format version {}, this build reads {}", format,
                                            kManifestFormatVersion));
  }
  Manifest m;
  m.map_id = field<std::string>(j, "map_id", source);
  try {
    validateMapId(m.map_id);
  } catch (const TileError& e) {
    throw manifestError(source, e.what());
  }
  m.manifest_version = field<std::uint64_t>(j, "manifest_version", source);
  m.tile_size_m = field<double>(j, "tile_size_m", source);
  m.voxel_size_m = field<double>(j, "voxel_size_m", source);
  if (!(m.tile_size_m > 0.0) || !std::isfinite(m.tile_size_m) || !(m.voxel_size_m > 0.0) ||
      !std::isfinite(m.voxel_size_m)) {
    throw manifestError(source, "tile_size_m and voxel_size_m must be finite and > 0");
  }
  m.updated_ns = field<std::int64_t>(j, "updated_ns", source);
  const auto tiles = j.find("tiles");
  if (tiles == j.end() || !tiles->is_array()) throw manifestError(source, "no 'tiles' array");
  for (const json& entry : *tiles) m.tiles.push_back(entryFromJson(entry, m, source));
  std::sort(m.tiles.begin(), m.tiles.end(),
            [](const ManifestEntry& a, const ManifestEntry& b) { return a.id < b.id; });
  for (std::size_t i = 1; i < m.tiles.size(); ++i) {
    if (m.tiles[i - 1].id == m.tiles[i].id) {
      throw manifestError(source, fmt::format("tile '{}' listed twice", m.tiles[i].name));
    }
  }
  return m;
}

}  // namespace duloc::map_tiles
