// The tiler and the prior map agree on the voxel of every point. Patches of map points lying
// exactly on a voxel boundary, or one float ulp either side of it, are tiled by the real tiler
// and loaded into the real PriorMap through loadAllTiles; every point is then found in the voxel
// the tiler fitted its plane in. Edges like 0.3 m are where a float quotient used to disagree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "../map_tiles/tiles_test_support.hpp"
#include "duloc/localization/prior_map_tiles.hpp"
#include "duloc/map_tiles/plane_fit.hpp"
#include "duloc/map_tiles/tile_store.hpp"
#include "duloc/map_tiles/tiler.hpp"

namespace duloc::localization {
namespace {

using map_tiles::TilePoint;

constexpr double kTileSize = 50.0;  // [m]

/// 4 x 4 points with coordinate `axis` = `boundary`, well inside voxel `cell` along the other two
/// axes: one plane, in one voxel by the tiler's rule, whichever side of the boundary that is.
std::vector<TilePoint> patch(int axis, float boundary, std::int32_t cell, double edge) {
  std::vector<TilePoint> points;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      float c[3];
      c[axis] = boundary;
      c[(axis + 1) % 3] = static_cast<float>((cell + 0.2 + 0.2 * i) * edge);
      c[(axis + 2) % 3] = static_cast<float>((cell + 0.2 + 0.2 * j) * edge);
      points.push_back(TilePoint{c[0], c[1], c[2], 0.0F});
    }
  }
  return points;
}

/// Whether a patch in `cell` along the other axes would be cut by a tile edge (two planes).
bool acrossTiles(std::int32_t cell, double edge) {
  return std::floor((cell + 0.2) * edge / kTileSize) != std::floor((cell + 0.8) * edge / kTileSize);
}

/// Every boundary k * edge for the given k on each axis, as the nearest float and its two
/// neighbours; the patches lie apart along the other axes (on both sides of the origin).
std::vector<std::vector<TilePoint>> boundaryPatches(double edge) {
  std::vector<std::vector<TilePoint>> patches;
  std::int32_t cell = 100;
  for (int axis = 0; axis < 3; ++axis) {
    for (const std::int32_t k : {-12345, -3, -1, 0, 1, 2, 7, 12345}) {
      const auto on = static_cast<float>(k * edge);
      for (const float boundary :
           {std::nextafter(on, -HUGE_VALF), on, std::nextafter(on, HUGE_VALF)}) {
        const std::int32_t side = patches.size() % 2 == 0 ? 1 : -1;
        while (acrossTiles(side * cell, edge)) cell += 3;
        patches.push_back(patch(axis, boundary, side * cell, edge));
        cell += 3;
      }
    }
  }
  return patches;
}

class PriorMapFromTiles : public ::testing::TestWithParam<double> {};

TEST_P(PriorMapFromTiles, FindsEveryPointInTheVoxelTheTilerPutItIn) {
  const double edge = GetParam();
  const std::vector<std::vector<TilePoint>> patches = boundaryPatches(edge);
  std::vector<TilePoint> map;
  for (const auto& p : patches) map.insert(map.end(), p.begin(), p.end());
  const map_tiles::test::TempDir temp;
  map_tiles::TilerParams tiler;
  tiler.tile_size_m = kTileSize;
  tiler.planes.voxel_size_m = edge;
  map_tiles::tileMap(map, temp.sub("tiles"), tiler);
  const map_tiles::TileStore store = map_tiles::TileStore::open(temp.sub("tiles"));
  core::PriorMapParams params;
  params.voxel_size = store.manifest().voxel_size_m;
  core::PriorMap prior(params);
  ASSERT_EQ(loadAllTiles(store, prior), patches.size())
      << "one plane per patch, none lost to a shared voxel";

  std::size_t planes = 0;
  for (const map_tiles::ManifestEntry& entry : store.manifest().tiles) {
    for (const map_tiles::VoxelPlane& plane : store.readTile(entry.id).planes) {
      ++planes;
      const std::optional<core::PriorPlane> held = prior.planeAt(plane.key);
      ASSERT_TRUE(held.has_value()) << plane.key.x << " " << plane.key.y << " " << plane.key.z;
      EXPECT_EQ(held->centroid,
                Eigen::Vector3f(plane.centroid[0], plane.centroid[1], plane.centroid[2]));
    }
  }
  EXPECT_EQ(planes, patches.size());
  for (const auto& points : patches) {
    for (const TilePoint& p : points) {
      const Eigen::Vector3d p_map(p.x, p.y, p.z);
      const core::VoxelKey tiled = map_tiles::voxelKeyOf(p, edge);
      EXPECT_EQ(prior.voxelOf(p_map), tiled) << p.x << " " << p.y << " " << p.z;
      const std::optional<core::PriorPlane> held = prior.planeAt(tiled);
      ASSERT_TRUE(held.has_value()) << p.x << " " << p.y << " " << p.z;
      const std::optional<core::PriorMatch> match = prior.findPlane(p_map);
      ASSERT_TRUE(match.has_value());
      EXPECT_EQ(match->plane.point, held->centroid.cast<double>());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(VoxelEdges, PriorMapFromTiles,
                         ::testing::Values(1.0, 0.5, 0.3, 0.2, 0.15));

}  // namespace
}  // namespace duloc::localization
