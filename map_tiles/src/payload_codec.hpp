// The uncompressed tile payload: point records then plane records (layout in README.md).
#pragma once

#include <cstdint>
#include <vector>

#include "duloc/map_tiles/tile.hpp"

namespace duloc::map_tiles::detail {

std::vector<std::uint8_t> encodePayload(const std::vector<TilePoint>& points,
                                        const std::vector<VoxelPlane>& planes);

/// Parses exactly `point_count` points and `plane_count` planes from `raw` (whose size the caller
/// has checked) and rejects non-finite values, non-unit normals and unsorted planes.
void decodePayload(const std::vector<std::uint8_t>& raw, std::uint64_t point_count,
                   std::uint64_t plane_count, Tile& tile);

}  // namespace duloc::map_tiles::detail
