// Conversions between the in-memory catalog and the generated DDS manifest type.
#pragma once

#include <map_service.h>

#include "duloc/map_service/tile_catalog.hpp"

namespace duloc::map_service {

msg::TileManifest toMsg(const TileCatalog& catalog, std::int64_t stamp_ns);

/// Entries come back sorted by name whatever order the sender used.
TileCatalog fromMsg(const msg::TileManifest& manifest);

/// "OK", "NOT_FOUND", ...: for logs and tool output.
const char* toString(msg::TileStatus status);

}  // namespace duloc::map_service
