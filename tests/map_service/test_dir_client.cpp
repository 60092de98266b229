// The tile store adapter and the tile client over a local tile directory: selection as the
// vehicle moves, LRU budget, outdated tiles after re-tiling, corrupt files on disk.
#include <gtest/gtest.h>

#include <fstream>

#include "duloc/map_tiles/sha256.hpp"
#include "duloc/map_tiles/store_tile_source.hpp"
#include "duloc/map_tiles/tile_id.hpp"
#include "duloc/tile_client/dir_tile_transport.hpp"
#include "duloc/tile_client/tile_client.hpp"
#include "map_service_support.hpp"

namespace duloc::tile_client {
namespace {

namespace mst = map_service::testing;
using std::chrono::milliseconds;

mst::SyntheticStoreParams smallGrid() {
  mst::SyntheticStoreParams p;
  p.tiles_x = 6;
  p.tiles_y = 2;
  p.points_per_tile = 500;
  return p;
}

void flipByte(const std::filesystem::path& file) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(300);
  char c = 0;
  f.read(&c, 1);
  c = static_cast<char>(c ^ 0x40);
  f.seekp(300);
  f.write(&c, 1);
}

TEST(StoreTileSource, ServesVerifiedBytesAndNoticesChanges) {
  mst::TempDir dir("store_source");
  const auto manifest = mst::writeSyntheticStore(dir.path(), smallGrid());
  map_tiles::StoreTileSource source(dir.path());
  const auto catalog = source.catalog();
  ASSERT_EQ(catalog.tiles.size(), 12u);
  EXPECT_EQ(catalog.map_id, "synthetic");
  const auto& entry = catalog.tiles.front();
  const auto bytes = source.readTile(entry.name, entry.version);
  EXPECT_EQ(map_tiles::toHex(map_tiles::sha256(bytes.data(), bytes.size())), entry.sha256);
  EXPECT_EQ(bytes.size(), entry.size_bytes);
  EXPECT_THROW(source.readTile(entry.name, entry.version + 1), map_tiles::TileSourceError);
  EXPECT_FALSE(source.refresh());
  mst::changeTiles(dir.path(), {entry.name}, smallGrid(), 99);
  EXPECT_TRUE(source.refresh());
  EXPECT_EQ(source.catalog().manifest_version, manifest.manifest_version + 1);
  EXPECT_GT(source.catalog().find(entry.name)->version, entry.version);
  EXPECT_EQ(source.catalog().find(catalog.tiles.back().name)->version,
            catalog.tiles.back().version);
}

TEST(StoreTileSource, CorruptFileOnDiskIsAnErrorNamingTheTile) {
  mst::TempDir dir("store_corrupt");
  const auto manifest = mst::writeSyntheticStore(dir.path(), smallGrid());
  map_tiles::StoreTileSource source(dir.path());
  const auto& entry = manifest.tiles.at(3);
  flipByte(dir.path() / entry.file);
  try {
    source.readTile(entry.name, entry.version);
    FAIL() << "corrupt tile served";
  } catch (const map_tiles::TileSourceError& e) {
    EXPECT_NE(std::string(e.what()).find(entry.name), std::string::npos) << e.what();
  }
  EXPECT_THROW(map_tiles::StoreTileSource(dir.path() / "missing"), map_tiles::TileSourceError);
}

TileClientConfig dirConfig() {
  TileClientConfig c;
  c.client_id = "IGV05";
  c.selection.radius_m = 30.0;
  c.selection.prefetch_horizon_s = 0.0;
  c.keep_file_bytes = true;
  return c;
}

TEST(DirTileClient, HoldsTilesAroundTheVehicleAndEvictsBehindIt) {
  mst::TempDir dir("dir_client");
  const auto manifest = mst::writeSyntheticStore(dir.path(), smallGrid());
  TileClientConfig config = dirConfig();
  // Budget for the 4 tiles around the vehicle (file kept + decoded points): moving along the
  // row must evict every tile left behind.
  const auto one = manifest.tiles.front().size_bytes + 500 * sizeof(map_tiles::TilePoint);
  config.memory_budget_bytes = one * 4 + one / 2;
  TileClient client(config, std::make_unique<DirTileTransport>(dir.path(), 0.1));
  client.update({25.0, 50.0, 0.0}, {0.0, 0.0, 0.0});  // corner of 4 tiles
  ASSERT_TRUE(client.waitUntilLoaded(milliseconds(5000))) << client.missingTiles().size();
  auto held = client.heldVersions();
  ASSERT_EQ(held.size(), 4u);
  for (const auto& info : held) {
    EXPECT_FALSE(info.outdated);
    EXPECT_EQ(info.sha256, manifest.find(info.name)->sha256);
    EXPECT_EQ(info.source, "dir:" + dir.path().string());
  }
  const auto tile = client.tile(map_tiles::tileName({0, 0}));
  ASSERT_TRUE(tile && tile->tile);
  EXPECT_EQ(tile->tile->points.size(), 500u);
  client.update({275.0, 50.0, 0.0}, {0.0, 0.0, 0.0});  // far end: tiles 5 and 4 of both rows
  ASSERT_TRUE(client.waitUntilLoaded(milliseconds(5000)));
  EXPECT_NE(client.tile(map_tiles::tileName({5, 1})), nullptr);
  EXPECT_GT(client.stats().evictions, 0u);
  EXPECT_LE(client.stats().held_bytes, config.memory_budget_bytes);
  EXPECT_EQ(client.tile(map_tiles::tileName({0, 0})), nullptr);
}

TEST(DirTileClient, PrefetchesAheadAlongTheVelocity) {
  mst::TempDir dir("dir_prefetch");
  mst::writeSyntheticStore(dir.path(), smallGrid());
  TileClientConfig config = dirConfig();
  config.selection.radius_m = 10.0;
  config.selection.prefetch_horizon_s = 8.0;
  config.selection.prefetch_radius_m = 3.0;
  TileClient client(config, std::make_unique<DirTileTransport>(dir.path(), 0.1));
  // At (25, 25) inside tile (0, 0); at 10 m/s along +x the look-ahead point is (105, 25).
  client.update({25.0, 25.0, 0.0}, {10.0, 0.0, 0.0});
  ASSERT_TRUE(client.waitUntilLoaded(milliseconds(5000)));
  std::vector<std::string> held;
  for (const auto& info : client.heldVersions()) held.push_back(info.name);
  EXPECT_EQ(held,
            (std::vector<std::string>{map_tiles::tileName({0, 0}), map_tiles::tileName({2, 0})}));
  client.update({25.0, 25.0, 0.0}, {0.0, 10.0, 0.0});  // along +y: (25, 105) is 5 m off the map
  ASSERT_TRUE(client.waitUntilLoaded(milliseconds(5000)));
  EXPECT_EQ(client.stats().wanted_tiles, 1u);
}

TEST(DirTileClient, RetiledTilesBecomeOutdatedThenRefetched) {
  mst::TempDir dir("dir_reload");
  const auto manifest = mst::writeSyntheticStore(dir.path(), smallGrid());
  TileClient client(dirConfig(), std::make_unique<DirTileTransport>(dir.path(), 0.05));
  client.update({25.0, 50.0, 0.0}, {0.0, 0.0, 0.0});
  ASSERT_TRUE(client.waitUntilLoaded(milliseconds(5000)));
  const std::string changed = map_tiles::tileName({0, 1});
  const auto before = client.tile(changed)->version;
  const auto after = mst::changeTiles(dir.path(), {changed}, smallGrid(), 7);
  ASSERT_TRUE(client.waitForManifestVersion(after.manifest_version, milliseconds(5000)));
  ASSERT_TRUE(client.waitUntilLoaded(milliseconds(5000)));
  EXPECT_GE(client.stats().outdated_seen, 1u);
  const auto now = client.tile(changed);
  ASSERT_TRUE(now);
  EXPECT_GT(now->version, before);
  EXPECT_EQ(now->sha256, after.find(changed)->sha256);
  for (const auto& info : client.heldVersions()) EXPECT_FALSE(info.outdated) << info.name;
  EXPECT_EQ(client.tile(map_tiles::tileName({0, 0}))->version, manifest.tiles.front().version);
}

TEST(DirTileClient, CorruptTileIsNotHeldAndWaitTimesOut) {
  mst::TempDir dir("dir_bad");
  const auto manifest = mst::writeSyntheticStore(dir.path(), smallGrid());
  const auto* bad = manifest.find(map_tiles::tileName({1, 1}));
  flipByte(dir.path() / bad->file);
  TileClientConfig config = dirConfig();
  config.retry.attempt_timeout_s = 0.1;
  config.retry.backoff_initial_s = 0.01;
  config.retry.max_attempts = 2;
  TileClient client(config, std::make_unique<DirTileTransport>(dir.path(), 0.1));
  client.update({25.0, 50.0, 0.0}, {0.0, 0.0, 0.0});
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(client.waitUntilLoaded(milliseconds(1500)));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, milliseconds(2500));
  EXPECT_EQ(client.missingTiles(), std::vector<std::string>{bad->name});
  EXPECT_EQ(client.tile(bad->name), nullptr);
  EXPECT_GE(client.stats().unavailable, 1u);
  EXPECT_GE(client.stats().failed_fetches, 1u);
  EXPECT_EQ(client.heldVersions().size(), 3u);
}

}  // namespace
}  // namespace duloc::tile_client
