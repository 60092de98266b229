// The fixed 256-byte tile header (layout in map_tiles/README.md).
#pragma once

#include <cstdint>
#include <vector>

#include "duloc/map_tiles/tile.hpp"

namespace duloc::map_tiles::detail {

constexpr std::uint32_t kCompressionZstd = 1;
constexpr std::size_t kPointRecordBytes = 16;
constexpr std::size_t kPlaneRecordBytes = 48;

/// Header bytes with the header hash filled; the caller has set every field.
std::vector<std::uint8_t> encodeHeader(const TileHeader& header);

}  // namespace duloc::map_tiles::detail
