// manifest.json: exact round trip, strict reading (missing keys, bad names, unsafe file names,
// duplicates), and the radius query agents use.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "duloc/map_tiles/manifest.hpp"
#include "duloc/map_tiles/sha256.hpp"
#include "duloc/map_tiles/tile_error.hpp"

namespace duloc::map_tiles {
namespace {

ManifestEntry entry(TileId id, std::uint64_t version) {
  ManifestEntry e;
  e.id = id;
  e.name = tileName(id);
  e.file = tileFileName(id, version);
  e.bounds = tileBounds(id, 50.0);
  e.min_z_m = -1.25f;
  e.max_z_m = 7.125f;
  e.version = version;
  e.size_bytes = 1000 + static_cast<std::uint64_t>(id.ix);
  const std::uint8_t seed[2] = {static_cast<std::uint8_t>(id.ix), static_cast<std::uint8_t>(id.iy)};
  e.sha256 = toHex(sha256(seed, 2));
  e.content_sha256 = toHex(sha256(seed, 1));
  e.point_count = 12345;
  e.plane_count = 678;
  e.created_ns = 1'797'000'000'123'456'789LL;
  return e;
}

Manifest sample() {
  Manifest m;
  m.map_id = "port";
  m.manifest_version = 17;
  m.tile_size_m = 50.0;
  m.voxel_size_m = 1.0;
  m.updated_ns = 1'797'000'001'000'000'000LL;
  m.tiles = {entry({-1, 0}, 3), entry({0, 0}, 17), entry({0, 1}, 1), entry({2, -3}, 9)};
  return m;
}

TileErrorKind parseError(const std::string& json) {
  try {
    manifestFromJson(json, "test.json");
  } catch (const TileError& e) {
    EXPECT_NE(std::string(e.what()).find("test.json"), std::string::npos) << e.what();
    return e.kind();
  }
  ADD_FAILURE() << "accepted: " << json;
  return TileErrorKind::kIo;
}

TEST(Manifest, JsonRoundTripIsExact) {
  const Manifest m = sample();
  const Manifest back = manifestFromJson(manifestToJson(m));
  EXPECT_EQ(back.map_id, m.map_id);
  EXPECT_EQ(back.manifest_version, m.manifest_version);
  EXPECT_EQ(back.updated_ns, m.updated_ns);
  ASSERT_EQ(back.tiles.size(), m.tiles.size());
  for (std::size_t i = 0; i < m.tiles.size(); ++i) {
    const ManifestEntry &a = m.tiles[i], &b = back.tiles[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.file, b.file);
    EXPECT_EQ(a.version, b.version);
    EXPECT_EQ(a.size_bytes, b.size_bytes);
    EXPECT_EQ(a.sha256, b.sha256);
    EXPECT_EQ(a.content_sha256, b.content_sha256);
    EXPECT_EQ(a.point_count, b.point_count);
    EXPECT_EQ(a.plane_count, b.plane_count);
    EXPECT_EQ(a.created_ns, b.created_ns);
    EXPECT_EQ(a.min_z_m, b.min_z_m);
    EXPECT_EQ(a.max_z_m, b.max_z_m);
    EXPECT_DOUBLE_EQ(a.bounds.min_x, b.bounds.min_x);
    EXPECT_DOUBLE_EQ(a.bounds.max_y, b.bounds.max_y);
  }
  const auto j = nlohmann::json::parse(manifestToJson(m));
  EXPECT_EQ(j.at("tiles").at(3).at("bounds").at("min_y_m").get<double>(), -150.0);
  EXPECT_EQ(j.at("tile_count").get<int>(), 4);
}

TEST(Manifest, FindByIdAndName) {
  const Manifest m = sample();
  ASSERT_NE(m.find(TileId{2, -3}), nullptr);
  EXPECT_EQ(m.find(TileId{2, -3})->version, 9u);
  EXPECT_EQ(m.find(TileId{2, 3}), nullptr);
  ASSERT_NE(m.find(std::string("t_-0001_+0000")), nullptr);
  EXPECT_EQ(m.find(std::string("t_-0001_+0000"))->id, (TileId{-1, 0}));
  EXPECT_EQ(m.find(std::string("nonsense")), nullptr);
}

TEST(Manifest, TilesWithinARadius) {
  const Manifest m = sample();
  // (10, 10) lies in (0, 0), 10 m from (-1, 0) and 40 m from (0, 1).
  auto ids = m.tilesWithin(10.0, 10.0, 5.0);
  EXPECT_EQ(ids, (std::vector<TileId>{{0, 0}}));
  ids = m.tilesWithin(10.0, 10.0, 41.0);
  EXPECT_EQ(ids, (std::vector<TileId>{{-1, 0}, {0, 0}, {0, 1}}));
  ids = m.tilesWithin(10.0, 10.0, 1000.0);
  EXPECT_EQ(ids.size(), 4u);
  EXPECT_TRUE(m.tilesWithin(-500.0, 500.0, 10.0).empty());
}

TEST(Manifest, MissingOrBadKeysAreNamed) {
  const std::string good = manifestToJson(sample());
  for (const char* key : {"map_id", "manifest_version", "tile_size_m", "tiles"}) {
    auto j = nlohmann::json::parse(good);
    j.erase(key);
    try {
      manifestFromJson(j.dump(), "test.json");
      ADD_FAILURE() << key;
    } catch (const TileError& e) {
      EXPECT_EQ(e.kind(), TileErrorKind::kBadManifest);
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  for (const char* key : {"version", "sha256", "size_bytes", "file", "ix"}) {
    auto j = nlohmann::json::parse(good);
    j["tiles"][1].erase(key);
    EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest) << key;
  }
}

TEST(Manifest, InconsistentOrUnsafeEntriesAreRefused) {
  const auto good = nlohmann::json::parse(manifestToJson(sample()));
  auto j = good;
  j["tiles"][0]["file"] = "../../etc/passwd";
  EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest);
  j = good;
  j["tiles"][0]["name"] = "t_+0009_+0009";
  EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest);
  j = good;
  j["tiles"][0]["sha256"] = "xyz";
  EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest);
  j = good;
  j["tiles"][0]["version"] = 0;
  EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest);
  j = good;
  j["tiles"][0]["version"] = "three";
  EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest);
  j = good;
  j["tiles"].push_back(j["tiles"][0]);
  EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest);
  j = good;
  j["format_version"] = 2;
  EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest);
  j = good;
  j["map_id"] = "has space";
  EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest);
  // Out-of-range numbers (found by fuzz_manifest: 1e30 cast to int64 was undefined behaviour).
  j = good;
  j["updated_ns"] = 1.797e30;
  EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest);
  j = good;
  j["tiles"][0]["ix"] = 4294967296LL;
  EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest);
  j = good;
  j["tiles"][0]["size_bytes"] = -5;
  EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest);
  j = good;
  j["tiles"][0]["version"] = 2.5;
  EXPECT_EQ(parseError(j.dump()), TileErrorKind::kBadManifest);
  j = good;
  j["tile_size_m"] = 50;  // an integer where a float is expected is fine
  EXPECT_NO_THROW(manifestFromJson(j.dump()));
  EXPECT_EQ(parseError("{ not json"), TileErrorKind::kBadManifest);
  EXPECT_EQ(parseError("[1, 2]"), TileErrorKind::kBadManifest);
}

}  // namespace
}  // namespace duloc::map_tiles
