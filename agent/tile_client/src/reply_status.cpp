// ReplyStatus from and to the wire's TileStatus (see reply_status.hpp).
#include "reply_status.hpp"

#include "duloc/common/enum_names.hpp"
#include "duloc/wire/catalog_msgs.hpp"

namespace duloc::tile_client {

static_assert(sameValue(ReplyStatus::kOk, msg::TILE_OK));
static_assert(sameValue(ReplyStatus::kNotFound, msg::TILE_NOT_FOUND));
static_assert(sameValue(ReplyStatus::kBadRequest, msg::TILE_BAD_REQUEST));
static_assert(sameValue(ReplyStatus::kUnavailable, msg::TILE_UNAVAILABLE));

ReplyStatus fromMsg(msg::TileStatus status) {
  return status <= msg::TILE_UNAVAILABLE ? static_cast<ReplyStatus>(status)
                                         : ReplyStatus::kUnavailable;
}

const char* toString(ReplyStatus status) {
  return wire::toString(static_cast<msg::TileStatus>(status));
}

}  // namespace duloc::tile_client
