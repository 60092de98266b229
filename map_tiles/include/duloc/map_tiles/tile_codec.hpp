// The tile file format: a fixed little-endian header (own SHA-256 included) followed by a
// zstd-compressed payload of points and voxel planes. Encoding fills the header's counts, sizes
// and hashes; decoding checks every field against the bytes actually there and against what the
// caller expects, and throws TileError instead of crashing or over-allocating.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "duloc/map_tiles/sha256.hpp"
#include "duloc/map_tiles/tile.hpp"
#include "duloc/map_tiles/tile_id.hpp"

namespace duloc::map_tiles {

/// Size of the fixed header at the start of every tile file.
constexpr std::size_t kTileHeaderBytes = 256;

struct EncodeOptions {
  int zstd_level = 3;  ///< 1 (fast) .. 19 (small); 3 is zstd's default
};

/// What the caller knows the tile must be; any field left empty is not checked.
struct TileExpectation {
  std::optional<std::string> map_id;
  std::optional<TileId> id;
  std::optional<std::uint64_t> tile_version;
  std::optional<Sha256Digest> file_sha256;  ///< of the whole file, as the manifest lists it
};

struct DecodeLimits {
  /// [bytes] largest uncompressed payload accepted: a hostile header cannot make the decoder
  /// allocate more than this (a 50 m tile of a dense map is ~10-30 MB).
  std::uint64_t max_raw_bytes = 512ull << 20;
};

/// Sorts points and planes into canonical order, fills the header's counts, z range, sizes and
/// hashes (the other header fields are taken as given) and returns the file bytes. Throws
/// TileError(kInvalidArgument) for a bad map id or non-finite sizes.
std::vector<std::uint8_t> encodeTile(Tile& tile, const EncodeOptions& options = {});

/// Reads only the header (checks magic, format version, header hash and field sanity, not the
/// payload). `size` may be the whole file or just its first kTileHeaderBytes.
TileHeader decodeTileHeader(const std::uint8_t* data, std::size_t size);

/// Full decode: header, payload hash, decompression, layout, then the expectation.
Tile decodeTile(const std::uint8_t* data, std::size_t size, const TileExpectation& expect = {},
                const DecodeLimits& limits = {});

inline Tile decodeTile(const std::vector<std::uint8_t>& bytes, const TileExpectation& expect = {},
                       const DecodeLimits& limits = {}) {
  return decodeTile(bytes.data(), bytes.size(), expect, limits);
}

/// SHA-256 of the uncompressed payload `tile` would encode to (points and planes in canonical
/// order); equal for two tiles exactly when their content is equal. Sorts `tile` in place.
Sha256Digest contentHash(Tile& tile);

/// Puts points and planes into the canonical order the format stores.
void canonicalize(Tile& tile);

/// Throws TileError(kInvalidArgument) unless `map_id` is 1-63 chars of [A-Za-z0-9_.-].
void validateMapId(const std::string& map_id);

}  // namespace duloc::map_tiles
