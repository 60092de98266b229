// The tile client's pure parts: tile selection with look-ahead, backoff, the LRU with its byte
// budget, and the hash / decode checks of arriving tiles.
#include <gtest/gtest.h>

#include <unordered_set>

#include "duloc/map_tiles/sha256.hpp"
#include "duloc/map_tiles/tile_codec.hpp"
#include "duloc/map_tiles/tile_id.hpp"
#include "duloc/tile_client/retry_policy.hpp"
#include "duloc/tile_client/tile_lru.hpp"
#include "duloc/tile_client/tile_selection.hpp"
#include "duloc/tile_client/tile_verify.hpp"

namespace duloc::tile_client {
namespace {

map_tiles::TileCatalog row(int n, double size) {
  map_tiles::TileCatalog catalog;
  catalog.map_id = "port";
  for (int ix = 0; ix < n; ++ix) {
    map_tiles::TileCatalogEntry e;
    e.name = map_tiles::tileName({ix, 0});
    e.ix = ix;
    e.min_x_m = ix * size;
    e.max_x_m = (ix + 1) * size;
    e.max_y_m = size;
    e.version = 1;
    catalog.tiles.push_back(e);
  }
  map_tiles::sortEntries(catalog);
  return catalog;
}

TEST(TileSelection, RadiusAndLookAheadAlongVelocity) {
  const auto catalog = row(20, 50.0);  // x from 0 to 1000 m
  SelectionParams params;
  params.radius_m = 60.0;
  params.prefetch_horizon_s = 10.0;
  params.prefetch_radius_m = 30.0;
  // At x = 125 (tile 2): within 60 m are tiles 1..3 (cells 50..200 reach to 65 and 185).
  const Selection still = selectTiles(catalog, 125.0, 25.0, 0.0, 0.0, params);
  EXPECT_EQ(still.near,
            (std::vector<std::string>{map_tiles::tileName({2, 0}), map_tiles::tileName({1, 0}),
                                      map_tiles::tileName({3, 0})}));
  EXPECT_TRUE(still.prefetch.empty());  // standing: the look-ahead point is where it stands
  // Driving +x at 10 m/s: look-ahead at x = 225 (30 m radius) adds tiles 4 (200..250, under it)
  // and 5 (25 m off), not tile 3 (already near).
  const Selection moving = selectTiles(catalog, 125.0, 25.0, 10.0, 0.0, params);
  EXPECT_EQ(moving.near, still.near);
  EXPECT_EQ(moving.prefetch,
            (std::vector<std::string>{map_tiles::tileName({4, 0}), map_tiles::tileName({5, 0})}));
  params.prefetch_horizon_s = 0.0;
  EXPECT_TRUE(selectTiles(catalog, 125.0, 25.0, 10.0, 0.0, params).prefetch.empty());
  params.radius_m = -1.0;
  EXPECT_THROW(validate(params), std::invalid_argument);
}

TEST(RetryPolicy, ExponentialCappedJittered) {
  RetryParams params;
  params.backoff_initial_s = 0.1;
  params.backoff_max_s = 1.0;
  params.jitter = 0.2;
  std::uint64_t state = 42;
  for (int retry = 1; retry <= 8; ++retry) {
    const double base = std::min(0.1 * std::pow(2.0, retry - 1), 1.0);
    for (int k = 0; k < 50; ++k) {
      const double d = backoffDelay(params, retry, state);
      EXPECT_GE(d, base * 0.8 - 1e-12);
      EXPECT_LE(d, base * 1.2 + 1e-12);
    }
  }
  params.jitter = 0.0;
  EXPECT_DOUBLE_EQ(backoffDelay(params, 3, state), 0.4);
  EXPECT_DOUBLE_EQ(backoffDelay(params, 30, state), 1.0);
  params.attempt_timeout_s = 2.0;
  EXPECT_DOUBLE_EQ(attemptTimeout(params, 1), 2.0);
  EXPECT_DOUBLE_EQ(attemptTimeout(params, 2), 4.0);
  EXPECT_DOUBLE_EQ(attemptTimeout(params, 3), 8.0);
  EXPECT_DOUBLE_EQ(attemptTimeout(params, 9), 8.0);
  params.max_attempts = 0;
  EXPECT_THROW(validate(params), std::invalid_argument);
}

std::shared_ptr<const HeldTile> heldOf(const std::string& name, std::size_t bytes) {
  auto t = std::make_shared<HeldTile>();
  t->name = name;
  t->file = std::make_shared<const std::vector<std::uint8_t>>(bytes, 0);
  return t;
}

TEST(TileLru, EvictsOldestButNeverWantedTiles) {
  TileLru lru;
  lru.put(heldOf("a", 100));
  lru.put(heldOf("b", 100));
  lru.put(heldOf("c", 100));
  EXPECT_EQ(lru.bytes(), 300u);
  ASSERT_NE(lru.get("a"), nullptr);  // a most recent; b is the oldest
  const auto evicted = lru.evict(150, {"b"});
  EXPECT_EQ(evicted, (std::vector<std::string>{"c", "a"}));  // b is wanted: kept over budget
  EXPECT_EQ(lru.bytes(), 100u);
  EXPECT_NE(lru.peek("b"), nullptr);
  lru.put(heldOf("b", 40));  // replacing adjusts the byte count
  EXPECT_EQ(lru.bytes(), 40u);
  EXPECT_EQ(lru.size(), 1u);
}

struct EncodedTile {
  std::vector<std::uint8_t> file;
  map_tiles::TileCatalogEntry entry;
};

EncodedTile encoded(const std::string& map_id) {
  map_tiles::Tile tile;
  tile.header.map_id = map_id;
  tile.header.id = {3, -2};
  tile.header.tile_version = 5;
  for (int i = 0; i < 100; ++i) {
    tile.points.push_back({150.0f + static_cast<float>(i) * 0.3f, -80.0f, 1.0f, 0.5f});
  }
  EncodedTile out;
  out.file = map_tiles::encodeTile(tile);
  out.entry.name = map_tiles::tileName(tile.header.id);
  out.entry.version = 5;
  out.entry.sha256 = map_tiles::toHex(map_tiles::sha256(out.file.data(), out.file.size()));
  return out;
}

TileResponse responseOf(const EncodedTile& t) {
  TileResponse r;
  r.name = t.entry.name;
  r.version = t.entry.version;
  r.sha256 = t.entry.sha256;
  r.data = t.file;
  r.source = "test";
  return r;
}

TEST(TileVerify, AcceptsIntactTileAndDecodesIt) {
  const EncodedTile t = encoded("port");
  const VerifyResult result = verifyResponse(responseOf(t), &t.entry, "port", {true, true});
  ASSERT_EQ(result.failure, VerifyFailure::kNone) << result.message;
  EXPECT_EQ(result.tile->version, 5u);
  EXPECT_EQ(result.tile->sha256, t.entry.sha256);
  ASSERT_TRUE(result.tile->tile);
  EXPECT_EQ(result.tile->tile->points.size(), 100u);
  ASSERT_TRUE(result.tile->file);
  EXPECT_EQ(*result.tile->file, t.file);
}

TEST(TileVerify, RejectsFlippedByteAndWrongMap) {
  const EncodedTile t = encoded("port");
  TileResponse flipped = responseOf(t);
  flipped.data[flipped.data.size() / 2] ^= 0x01;
  const VerifyResult bad = verifyResponse(flipped, &t.entry, "port", {});
  EXPECT_EQ(bad.failure, VerifyFailure::kHashMismatch);
  EXPECT_FALSE(bad.tile);
  // The reply's own hash is no excuse when the manifest lists that version.
  flipped.sha256 = map_tiles::toHex(map_tiles::sha256(flipped.data.data(), flipped.data.size()));
  EXPECT_EQ(verifyResponse(flipped, &t.entry, "port", {}).failure, VerifyFailure::kHashMismatch);
  // Intact bytes of another map's tile: the hash matches, decoding against the map id does not.
  const EncodedTile other = encoded("harbour");
  const VerifyResult wrong_map = verifyResponse(responseOf(other), &other.entry, "port", {});
  EXPECT_EQ(wrong_map.failure, VerifyFailure::kDecodeFailed);
  EXPECT_NE(wrong_map.message.find(other.entry.name), std::string::npos);
}

}  // namespace
}  // namespace duloc::tile_client
