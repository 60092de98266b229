// Tile grid arithmetic and the tile names.
#include "duloc/map_tiles/tile_id.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace duloc::map_tiles {
namespace {

std::int32_t gridIndex(double coordinate, double tile_size_m, const char* axis) {
  const double cell = std::floor(coordinate / tile_size_m);
  if (!std::isfinite(cell) || cell < std::numeric_limits<std::int32_t>::min() ||
      cell > std::numeric_limits<std::int32_t>::max()) {
    throw std::invalid_argument(fmt::format("tile grid: {} = {} is outside the grid of {} m tiles",
                                            axis, coordinate, tile_size_m));
  }
  return static_cast<std::int32_t>(cell);
}

// Parses "+0003" / "-0002": explicit sign, at least four digits.
bool parseSignedIndex(std::string_view text, std::int32_t& out) {
  if (text.size() < 5 || text.size() > 11 || (text[0] != '+' && text[0] != '-')) return false;
  std::int64_t value = 0;
  for (std::size_t i = 1; i < text.size(); ++i) {
    if (text[i] < '0' || text[i] > '9') return false;
    value = value * 10 + (text[i] - '0');
  }
  if (text[0] == '-') value = -value;
  if (value < std::numeric_limits<std::int32_t>::min() ||
      value > std::numeric_limits<std::int32_t>::max()) {
    return false;
  }
  out = static_cast<std::int32_t>(value);
  return true;
}

}  // namespace

TileId tileIdAt(double x_map, double y_map, double tile_size_m) {
  if (!(tile_size_m > 0.0) || !std::isfinite(tile_size_m)) {
    throw std::invalid_argument(fmt::format("tile grid: tile size {} m must be > 0", tile_size_m));
  }
  return TileId{gridIndex(x_map, tile_size_m, "x"), gridIndex(y_map, tile_size_m, "y")};
}

TileBounds tileBounds(const TileId& id, double tile_size_m) {
  return TileBounds{id.ix * tile_size_m, id.iy * tile_size_m, (id.ix + 1.0) * tile_size_m,
                    (id.iy + 1.0) * tile_size_m};
}

std::string tileName(const TileId& id) {
  // fmt's "+05d" counts the sign in the width: "+0003".
  return fmt::format("t_{:+05d}_{:+05d}", id.ix, id.iy);
}

TileId parseTileName(std::string_view name) {
  const auto fail = [&]() {
    return std::invalid_argument(
        fmt::format("'{}' is not a tile name (expected e.g. t_+0003_-0002)", name));
  };
  if (name.size() < 2 || name.substr(0, 2) != "t_") throw fail();
  const std::string_view rest = name.substr(2);
  const std::size_t sep = rest.find('_');
  if (sep == std::string_view::npos) throw fail();
  TileId id;
  if (!parseSignedIndex(rest.substr(0, sep), id.ix) ||
      !parseSignedIndex(rest.substr(sep + 1), id.iy)) {
    throw fail();
  }
  if (tileName(id) != name) throw fail();  // rejects non-canonical zero padding
  return id;
}

}  // namespace duloc::map_tiles
