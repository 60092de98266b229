// ReplyStatus against the wire's TileStatus (wire/idl/duloc/map_service.idl): the same values
// (checked at compile time in reply_status.cpp), so they cross by a cast, and the same names,
// spelled once by the wire (wire::toString).
#pragma once

#include <duloc/wire/gen/map_service.h>

#include "duloc/tile_client/tile_transport.hpp"

namespace duloc::tile_client {

/// A status outside the enum (from a newer server) reads as kUnavailable.
ReplyStatus fromMsg(msg::TileStatus status);

}  // namespace duloc::tile_client
