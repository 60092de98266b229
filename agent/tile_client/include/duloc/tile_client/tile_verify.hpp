// Turns a tile reply into a held tile only if it is intact: its bytes hash to what the manifest
// lists, and (when decoding) the file decodes as that map's tile at that version.
#pragma once

#include <memory>
#include <string>

#include "duloc/map_tiles/tile_catalog.hpp"
#include "duloc/tile_client/held_tile.hpp"
#include "duloc/tile_client/tile_transport.hpp"

namespace duloc::tile_client {

enum class VerifyFailure { kNone, kHashMismatch, kDecodeFailed };

struct VerifyResult {
  std::shared_ptr<const HeldTile> tile;  ///< set exactly when failure == kNone
  VerifyFailure failure = VerifyFailure::kNone;
  std::string message;  ///< why it was rejected
};

struct VerifyOptions {
  bool decode = true;            ///< decode points and planes (and check the header)
  bool keep_file_bytes = false;  ///< keep the file bytes in the held tile
};

/// Checks an OK reply against `listed` (the manifest entry of that tile, or nullptr when the
/// manifest does not list it: then the reply's own hash is the reference) and `map_id`.
VerifyResult verifyResponse(TileResponse response, const map_tiles::TileCatalogEntry* listed,
                            const std::string& map_id, const VerifyOptions& options);

}  // namespace duloc::tile_client
