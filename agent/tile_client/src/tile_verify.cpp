// Hash and decode checks of arriving tiles (see tile_verify.hpp).
#include "duloc/tile_client/tile_verify.hpp"

#include <utility>

#include "duloc/map_tiles/sha256.hpp"
#include "duloc/map_tiles/tile_codec.hpp"
#include "duloc/map_tiles/tile_error.hpp"
#include "duloc/map_tiles/tile_id.hpp"

namespace duloc::tile_client {

namespace {

VerifyResult rejected(VerifyFailure failure, std::string message) {
  VerifyResult result;
  result.failure = failure;
  result.message = std::move(message);
  return result;
}

}  // namespace

VerifyResult verifyResponse(TileResponse response, const map_tiles::TileCatalogEntry* listed,
                            const std::string& map_id, const VerifyOptions& options) {
  const std::string actual =
      map_tiles::toHex(map_tiles::sha256(response.data.data(), response.data.size()));
  // When the manifest lists this very version, its hash is the reference; a reply of another
  // version (the store changed meanwhile) must at least match the hash it states.
  const bool listed_same = listed != nullptr && listed->version == response.version;
  const std::string& expected = listed_same ? listed->sha256 : response.sha256;
  if (actual != expected) {
    return rejected(VerifyFailure::kHashMismatch,
                    "tile " + response.name + " v" + std::to_string(response.version) +
                        ": SHA-256 " + actual.substr(0, 12) + "... != listed " +
                        expected.substr(0, 12) + "...");
  }
  auto held = std::make_shared<HeldTile>();
  held->name = response.name;
  held->version = response.version;
  held->sha256 = actual;
  held->file_bytes = response.data.size();
  held->source = response.source;
  if (options.decode) {
    try {
      map_tiles::TileExpectation expect;
      if (!map_id.empty()) expect.map_id = map_id;
      expect.id = map_tiles::parseTileName(response.name);
      expect.tile_version = response.version;
      held->tile =
          std::make_shared<const map_tiles::Tile>(map_tiles::decodeTile(response.data, expect));
    } catch (const std::exception& e) {
      return rejected(VerifyFailure::kDecodeFailed,
                      "tile " + response.name + ": " + std::string(e.what()));
    }
  }
  if (options.keep_file_bytes || !options.decode) {
    held->file = std::make_shared<const std::vector<std::uint8_t>>(std::move(response.data));
  }
  VerifyResult result;
  result.tile = std::move(held);
  return result;
}

}  // namespace duloc::tile_client
