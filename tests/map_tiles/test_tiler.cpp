// The tiler on synthetic maps: every point lands in its cell exactly once, re-tiling the same
// map (in any order) changes nothing, a changed area bumps only its tiles, a vanished area is
// removed.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

#include "duloc/map_tiles/tile_error.hpp"
#include "duloc/map_tiles/tiler.hpp"
#include "tiles_test_support.hpp"

namespace duloc::map_tiles {
namespace {

using test::TempDir;

TilerParams params() {
  TilerParams p;
  p.map_id = "yard";
  p.tile_size_m = 25.0;
  return p;
}

TEST(Tiler, SplitPutsEveryFinitePointInItsCell) {
  std::vector<TilePoint> points = test::groundMap(-60.0, 40.0, -30.0, 30.0, 2.0, 1);
  points.push_back({std::nanf(""), 0.0f, 0.0f, 0.0f});
  points.push_back({1.0f, 1.0f, std::numeric_limits<float>::infinity(), 0.0f});
  std::size_t dropped = 0;
  const auto tiles = splitIntoTiles(points, 25.0, &dropped);
  EXPECT_EQ(dropped, 2u);
  std::size_t total = 0;
  for (const auto& [id, cell] : tiles) {
    const TileBounds b = tileBounds(id, 25.0);
    for (const TilePoint& p : cell) {
      ASSERT_GE(p.x, b.min_x);
      ASSERT_LT(p.x, b.max_x);
      ASSERT_GE(p.y, b.min_y);
      ASSERT_LT(p.y, b.max_y);
    }
    total += cell.size();
  }
  EXPECT_EQ(total, points.size() - 2);
  EXPECT_EQ(tiles.size(), 5u * 4u);  // x: [-75,-50)..[25,50); y: [-50,-25)..[25,50)
  EXPECT_EQ(tiles.begin()->first, (TileId{-3, -2}));
}

TEST(Tiler, PartitionInPlaceMatchesTheSplit) {
  std::vector<TilePoint> points = test::groundMap(-60.0, 40.0, -30.0, 30.0, 3.0, 11);
  points.insert(points.begin() + 100, TilePoint{1.0f, std::nanf(""), 0.0f, 0.0f});
  const auto split = splitIntoTiles(points, 25.0);
  std::size_t dropped = 0;
  std::vector<TilePoint> partitioned = points;
  const std::vector<TileRange> ranges = partitionByTile(partitioned, 25.0, &dropped);
  EXPECT_EQ(dropped, 1u);
  EXPECT_EQ(partitioned.size(), points.size() - 1);
  ASSERT_EQ(ranges.size(), split.size());
  auto it = split.begin();
  const auto byValue = [](const TilePoint& a, const TilePoint& b) {
    return std::tie(a.x, a.y, a.z, a.intensity) < std::tie(b.x, b.y, b.z, b.intensity);
  };
  for (std::size_t i = 0; i < ranges.size(); ++i, ++it) {
    EXPECT_EQ(ranges[i].id, it->first);
    if (i > 0) {
      EXPECT_EQ(ranges[i].begin, ranges[i - 1].end);
    }
    std::vector<TilePoint> mine(partitioned.begin() + static_cast<long>(ranges[i].begin),
                                partitioned.begin() + static_cast<long>(ranges[i].end));
    std::vector<TilePoint> theirs = it->second;
    std::sort(mine.begin(), mine.end(), byValue);
    std::sort(theirs.begin(), theirs.end(), byValue);
    EXPECT_EQ(mine, theirs) << tileName(ranges[i].id);
  }
  std::vector<TilePoint> none;
  EXPECT_TRUE(partitionByTile(none, 25.0).empty());
}

TEST(Tiler, WritesAStoreThatReadsBackTheMap) {
  TempDir temp;
  const std::vector<TilePoint> points = test::groundMap(0.0, 75.0, 0.0, 50.0, 10.0, 2);
  const TilingReport r = tileMap(points, temp.sub("tiles"), params());
  EXPECT_EQ(r.points_in, points.size());
  EXPECT_EQ(r.tiles_total, 6u);
  EXPECT_EQ(r.tiles_written, 6u);
  EXPECT_EQ(r.manifest_version, 1u);
  // 3750 voxels of 1 m^2 at 10 points/m^2: ~97 % hold the 5 points a plane needs.
  EXPECT_GT(r.planes_total, 3500u);
  EXPECT_LE(r.planes_total, 3750u);
  const TileStore store = TileStore::open(temp.sub("tiles"));
  std::size_t read_points = 0, read_planes = 0;
  std::uint64_t bytes = 0;
  for (const ManifestEntry& e : store.manifest().tiles) {
    const Tile t = store.readTile(e.id);
    read_points += t.points.size();
    read_planes += t.planes.size();
    bytes += e.size_bytes;
    for (const VoxelPlane& p : t.planes) ASSERT_GE(p.point_count, 5u);
  }
  EXPECT_EQ(read_points, points.size());
  EXPECT_EQ(read_planes, r.planes_total);
  EXPECT_EQ(bytes, r.bytes_on_disk);
}

TEST(Tiler, RetilingBumpsOnlyTheChangedTiles) {
  TempDir temp;
  std::vector<TilePoint> points = test::groundMap(0.0, 100.0, 0.0, 50.0, 2.0, 3);
  tileMap(points, temp.sub("tiles"), params());
  const Manifest first = TileStore::open(temp.sub("tiles")).manifest();
  ASSERT_EQ(first.tiles.size(), 8u);

  std::mt19937 rng(5);  // same map, other point order: nothing to do
  std::shuffle(points.begin(), points.end(), rng);
  TilingReport r = tileMap(points, temp.sub("tiles"), params());
  EXPECT_EQ(r.tiles_written, 0u);
  EXPECT_EQ(r.tiles_unchanged, 8u);
  EXPECT_EQ(r.manifest_version, 1u);

  // A container appears in tile (1, 0) = [25, 50) x [0, 25); a point moves in (3, 1).
  for (int i = 0; i < 300; ++i) {
    points.push_back({30.0f + 0.01f * static_cast<float>(i), 10.0f, 2.5f, 0.0f});
  }
  for (TilePoint& p : points) {
    if (p.x >= 80.0f && p.y >= 30.0f) {
      p.z += 0.5f;
      break;
    }
  }
  r = tileMap(points, temp.sub("tiles"), params());
  EXPECT_EQ(r.tiles_written, 2u);
  EXPECT_EQ(r.tiles_unchanged, 6u);
  EXPECT_EQ(r.manifest_version, 2u);
  const Manifest second = TileStore::open(temp.sub("tiles")).manifest();
  for (const ManifestEntry& e : second.tiles) {
    const bool changed = e.id == TileId{1, 0} || e.id == TileId{3, 1};
    EXPECT_EQ(e.version, changed ? 2u : 1u) << e.name;
    EXPECT_EQ(e.content_sha256 != first.find(e.id)->content_sha256, changed) << e.name;
  }
}

TEST(Tiler, TilesTheMapNoLongerCoversAreRemovedUnlessKept) {
  TempDir temp;
  tileMap(test::groundMap(0.0, 50.0, 0.0, 25.0, 1.0, 4), temp.sub("tiles"), params());
  const std::vector<TilePoint> half = test::groundMap(0.0, 25.0, 0.0, 25.0, 1.0, 4);
  TilerParams keep = params();
  keep.remove_missing = false;
  TilingReport r = tileMap(half, temp.sub("tiles"), keep);
  EXPECT_EQ(r.tiles_removed, 0u);
  EXPECT_EQ(TileStore::open(temp.sub("tiles")).manifest().tiles.size(), 2u);
  r = tileMap(half, temp.sub("tiles"), params());
  EXPECT_EQ(r.tiles_removed, 1u);
  const Manifest m = TileStore::open(temp.sub("tiles")).manifest();
  ASSERT_EQ(m.tiles.size(), 1u);
  EXPECT_EQ(m.tiles[0].id, (TileId{0, 0}));
}

TEST(Tiler, RefusesBadParametersAndAnotherMapsStore) {
  TempDir temp;
  TilerParams bad = params();
  bad.tile_size_m = 0.0;
  EXPECT_THROW(tileMap({}, temp.sub("tiles"), bad), TileError);
  bad = params();
  bad.map_id = "";
  EXPECT_THROW(tileMap({}, temp.sub("tiles"), bad), TileError);
  bad = params();
  bad.encode.zstd_level = 40;
  EXPECT_THROW(tileMap({}, temp.sub("tiles"), bad), TileError);
  tileMap(test::groundMap(0.0, 10.0, 0.0, 10.0, 1.0, 6), temp.sub("tiles"), params());
  TilerParams other = params();
  other.map_id = "port";
  try {
    tileMap(test::groundMap(0.0, 10.0, 0.0, 10.0, 1.0, 6), temp.sub("tiles"), other);
    ADD_FAILURE();
  } catch (const TileError& e) {
    EXPECT_EQ(e.kind(), TileErrorKind::kWrongMap);
  }
}

TEST(Tiler, ReportsProgressPerTile) {
  TempDir temp;
  std::vector<std::size_t> seen;
  tileMap(test::groundMap(0.0, 75.0, 0.0, 25.0, 1.0, 7), temp.sub("tiles"), params(), {},
          [&](std::size_t done, std::size_t total) {
            EXPECT_EQ(total, 3u);
            seen.push_back(done);
          });
  EXPECT_EQ(seen, (std::vector<std::size_t>{1, 2, 3}));
}

}  // namespace
}  // namespace duloc::map_tiles
