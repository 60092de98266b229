// Stable short names of the tile error kinds.
#include "duloc/map_tiles/tile_error.hpp"

namespace duloc::map_tiles {

std::string_view toString(TileErrorKind kind) {
  switch (kind) {
    case TileErrorKind::kIo:
      return "io";
    case TileErrorKind::kTruncated:
      return "truncated";
    case TileErrorKind::kBadMagic:
      return "bad-magic";
    case TileErrorKind::kUnsupportedFormat:
      return "unsupported-format";
    case TileErrorKind::kCorruptHeader:
      return "corrupt-header";
    case TileErrorKind::kHashMismatch:
      return "hash-mismatch";
    case TileErrorKind::kCorruptPayload:
      return "corrupt-payload";
    case TileErrorKind::kTooLarge:
      return "too-large";
    case TileErrorKind::kWrongMap:
      return "wrong-map";
    case TileErrorKind::kWrongTile:
      return "wrong-tile";
    case TileErrorKind::kWrongVersion:
      return "wrong-version";
    case TileErrorKind::kNotFound:
      return "not-found";
    case TileErrorKind::kBadManifest:
      return "bad-manifest";
    case TileErrorKind::kInvalidArgument:
      return "invalid-argument";
  }
  return "unknown";
}

}  // namespace duloc::map_tiles
