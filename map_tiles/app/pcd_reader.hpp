// Reads a PCD prior map (any PCL-supported encoding) into tile points; PCL stays in the tiler.
#pragma once

#include <string>
#include <vector>

#include "duloc/map_tiles/tile.hpp"

namespace duloc::map_tiles {

/// Points x, y, z and, when the file has the field, intensity (else 0). Throws
/// std::runtime_error naming the file when it cannot be read or lacks x, y or z.
std::vector<TilePoint> readPcdMap(const std::string& path);

}  // namespace duloc::map_tiles
