// Which square grid cell of the `map` frame a tile covers, and its stable text name
// ("t_+0003_-0002") used for file names, the manifest and DDS tile ids.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace duloc::map_tiles {

struct TileId {
  std::int32_t ix = 0;  ///< floor(x / tile_size_m)
  std::int32_t iy = 0;  ///< floor(y / tile_size_m)

  friend bool operator==(const TileId& a, const TileId& b) { return a.ix == b.ix && a.iy == b.iy; }
  friend bool operator!=(const TileId& a, const TileId& b) { return !(a == b); }
  friend bool operator<(const TileId& a, const TileId& b) {
    return a.ix != b.ix ? a.ix < b.ix : a.iy < b.iy;
  }
};

/// Axis-aligned extent of a tile cell in the `map` frame.
struct TileBounds {
  double min_x = 0.0;  ///< [m]
  double min_y = 0.0;  ///< [m]
  double max_x = 0.0;  ///< [m] exclusive
  double max_y = 0.0;  ///< [m] exclusive
};

/// The cell holding (x, y) on a grid of `tile_size_m` squares anchored at the map origin.
/// Throws std::invalid_argument for a non-positive size or a coordinate beyond the int32 grid.
TileId tileIdAt(double x_map, double y_map, double tile_size_m);

/// The cell's square in the `map` frame.
TileBounds tileBounds(const TileId& id, double tile_size_m);

/// "t_+0003_-0002": sign always written, at least four digits, so names sort and never clash.
std::string tileName(const TileId& id);

/// Inverse of tileName(); throws std::invalid_argument naming the text when it is not a tile name.
TileId parseTileName(std::string_view name);

struct TileIdHash {
  std::size_t operator()(const TileId& id) const noexcept {
    const auto ux = static_cast<std::uint64_t>(static_cast<std::uint32_t>(id.ix));
    const auto uy = static_cast<std::uint64_t>(static_cast<std::uint32_t>(id.iy));
    return std::hash<std::uint64_t>{}((ux << 32) | uy);
  }
};

}  // namespace duloc::map_tiles
