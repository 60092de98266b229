// Geometric change detection: noise and scattered flips leave a tile unchanged, a connected
// block of vanished, new or moved planes (a container) changes it; and the tiler in geometric
// mode re-versions only the tile where a box appeared in a re-surveyed (re-noised) map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "duloc/map_tiles/tile_change.hpp"
#include "duloc/map_tiles/tile_error.hpp"
#include "duloc/map_tiles/tiler.hpp"
#include "tiles_test_support.hpp"

namespace duloc::map_tiles {
namespace {

using test::TempDir;

// Firm horizontal planes on an nx x ny voxel grid at z voxel 0.
Tile planeGrid(int nx, int ny) {
  Tile tile;
  for (int x = 0; x < nx; ++x) {
    for (int y = 0; y < ny; ++y) {
      VoxelPlane p;
      p.key = VoxelKey{x, y, 0};
      p.centroid[0] = static_cast<float>(x) + 0.5f;
      p.centroid[1] = static_cast<float>(y) + 0.5f;
      p.centroid[2] = 0.3f;
      p.planarity = 0.9f;
      p.thickness_m = 0.01f;
      p.point_count = 50;
      tile.planes.push_back(p);
    }
  }
  return tile;
}

void eraseIf(Tile& tile, const std::function<bool(const VoxelPlane&)>& pred) {
  tile.planes.erase(std::remove_if(tile.planes.begin(), tile.planes.end(), pred),
                    tile.planes.end());
}

TEST(TileChange, IdenticalAndNoisyPlanesAreUnchanged) {
  const Tile old_tile = planeGrid(40, 40);
  EXPECT_FALSE(compareTiles(old_tile, old_tile, {}).changed);
  Tile noisy = old_tile;
  std::mt19937 rng(1);
  std::normal_distribution<float> offset(0.0f, 0.02f), tilt(0.0f, 0.03f);
  for (VoxelPlane& p : noisy.planes) {
    p.centroid[2] += offset(rng);
    p.normal[0] = tilt(rng);
    const float n = std::sqrt(1.0f + p.normal[0] * p.normal[0]);
    p.normal[0] /= n;
    p.normal[2] = 1.0f / n;
  }
  const TileChange c = compareTiles(old_tile, noisy, {});
  EXPECT_FALSE(c.changed);
  EXPECT_EQ(c.firm_old, 1600u);
  EXPECT_LT(c.moved, 5u);
}

TEST(TileChange, ScatteredFlipsAreNoise) {
  const Tile old_tile = planeGrid(40, 40);
  Tile flipped = old_tile;
  // Every 7th voxel on a sparse lattice vanishes: many, but never adjacent.
  eraseIf(flipped, [](const VoxelPlane& p) { return p.key.x % 3 == 0 && p.key.y % 3 == 0; });
  const TileChange c = compareTiles(old_tile, flipped, {});
  EXPECT_GT(c.disappeared, 150u);
  EXPECT_EQ(c.largest_cluster, 1u);
  EXPECT_FALSE(c.changed);
}

TEST(TileChange, AConnectedBlockChangesTheTile) {
  const Tile old_tile = planeGrid(40, 40);
  Tile removed = old_tile;  // a 12 x 4 footprint vanishes
  eraseIf(removed, [](const VoxelPlane& p) {
    return p.key.x >= 10 && p.key.x < 22 && p.key.y >= 5 && p.key.y < 9;
  });
  TileChange c = compareTiles(old_tile, removed, {});
  EXPECT_EQ(c.disappeared, 48u);
  EXPECT_EQ(c.largest_cluster, 48u);
  EXPECT_TRUE(c.changed);

  c = compareTiles(removed, old_tile, {});  // the same block appearing
  EXPECT_EQ(c.appeared, 48u);
  EXPECT_TRUE(c.changed);

  Tile raised = old_tile;  // a block rising by 0.5 m
  for (VoxelPlane& p : raised.planes) {
    if (p.key.x < 7 && p.key.y < 7) p.centroid[2] += 0.5f;
  }
  c = compareTiles(old_tile, raised, {});
  EXPECT_EQ(c.moved, 49u);
  EXPECT_TRUE(c.changed);

  ChangeParams lenient;
  lenient.min_cluster_voxels = 50;
  EXPECT_FALSE(compareTiles(old_tile, raised, lenient).changed);
}

TEST(TileChange, LoosePlanesDoNotTakePart) {
  const Tile old_tile = planeGrid(20, 20);
  Tile loose = old_tile;
  for (VoxelPlane& p : loose.planes) p.planarity = 0.2f;
  const TileChange c = compareTiles(old_tile, loose, {});
  EXPECT_EQ(c.moved + c.appeared + c.disappeared, 0u);
  EXPECT_FALSE(c.changed);
  ChangeParams bad;
  bad.min_planarity = 2.0;
  EXPECT_THROW(validate(bad), TileError);
}

TEST(TileChange, GeometricRetilingOfAReSurveyedMapBumpsOnlyTheChangedTile) {
  TempDir temp;
  TilerParams params;
  params.map_id = "yard";
  params.tile_size_m = 25.0;
  params.change_detection = ChangeDetection::kGeometric;
  const auto day1 = test::groundMap(0.0, 100.0, 0.0, 50.0, 30.0, 1);
  TilingReport r = tileMap(day1, temp.sub("tiles"), params);
  ASSERT_EQ(r.tiles_written, 8u);
  // Day 2: an independent sample of the same ground (every point differs) plus a 40 ft
  // container (12 x 2.4 x 2.6 m, long sides and top seen) in tile (2, 1) = [50, 75) x [25, 50).
  auto day2 = test::groundMap(0.0, 100.0, 0.0, 50.0, 30.0, 2);
  const auto add = [&](double x, double y, double z) {
    day2.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), 9.0f});
  };
  for (double x = 53.0; x < 65.0; x += 0.15) {
    for (double z = 0.6; z < 3.2; z += 0.15) {
      add(x, 32.0, z);
      add(x, 34.4, z);
    }
    for (double y = 32.0; y < 34.4; y += 0.15) add(x, y, 3.2);
  }
  r = tileMap(day2, temp.sub("tiles"), params);
  EXPECT_EQ(r.tiles_written, 1u);
  EXPECT_EQ(r.tiles_similar, 7u);
  const Manifest m = TileStore::open(temp.sub("tiles")).manifest();
  for (const ManifestEntry& e : m.tiles) {
    EXPECT_EQ(e.version, (e.id == TileId{2, 1}) ? 2u : 1u) << e.name;
  }

  params.change_detection = ChangeDetection::kContentHash;  // every point differs: all bumped
  r = tileMap(test::groundMap(0.0, 100.0, 0.0, 50.0, 30.0, 5), temp.sub("tiles"), params);
  EXPECT_EQ(r.tiles_written, 8u);
}

TEST(TileChange, RetilingRepairsADamagedTile) {
  TempDir temp;
  TilerParams params;
  params.map_id = "yard";
  const auto map = test::groundMap(0.0, 100.0, 0.0, 50.0, 2.0, 1);
  tileMap(map, temp.sub("tiles"), params);
  TileStore store = TileStore::open(temp.sub("tiles"));
  const ManifestEntry e = store.manifest().tiles.at(1);
  std::filesystem::resize_file(store.pathOf(e), e.size_bytes / 2);
  ASSERT_FALSE(store.verify().ok());
  const TilingReport r = tileMap(map, temp.sub("tiles"), params);  // same map, exact mode
  EXPECT_EQ(r.tiles_written, 1u);
  EXPECT_TRUE(TileStore::open(temp.sub("tiles")).verify().ok());
}

}  // namespace
}  // namespace duloc::map_tiles
