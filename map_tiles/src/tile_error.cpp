// Stable short names of the tile error kinds.
#include "duloc/map_tiles/tile_error.hpp"

#include <array>

#include "duloc/common/enum_names.hpp"

namespace duloc::map_tiles {

namespace {

/// In the order of TileErrorKind.
constexpr std::array<const char*, 14> kNames = {"io",
                                                "truncated",
                                                "bad-magic",
                                                "unsupported-format",
                                                "corrupt-header",
                                                "hash-mismatch",
                                                "corrupt-payload",
                                                "too-large",
                                                "wrong-map",
                                                "wrong-tile",
                                                "wrong-version",
                                                "not-found",
                                                "bad-manifest",
                                                "invalid-argument"};
static_assert(kNames.size() == enumCount(TileErrorKind::kInvalidArgument));

}  // namespace

std::string_view toString(TileErrorKind kind) { return enumName(kind, kNames, "unknown"); }

}  // namespace duloc::map_tiles
