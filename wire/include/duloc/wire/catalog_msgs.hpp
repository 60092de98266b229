// Conversions between the in-memory catalog and the generated DDS manifest type.
#pragma once

#include <duloc/wire/gen/map_service.h>

#include "duloc/map_tiles/tile_catalog.hpp"

namespace duloc::wire {

msg::TileManifest toMsg(const map_tiles::TileCatalog& catalog, std::int64_t stamp_ns);

/// Entries come back sorted by name whatever order the sender used.
map_tiles::TileCatalog fromMsg(const msg::TileManifest& manifest);

/// "OK", "NOT_FOUND", ...: for logs and tool output.
const char* toString(msg::TileStatus status);

}  // namespace duloc::wire
