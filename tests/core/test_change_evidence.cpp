// Map-change evidence: the prior-map occupancy grid, and the sweep matcher's per-cell counts of
// points the local map explains but the prior map's planes (and points) do not.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "duloc/core/estimator_params.hpp"
#include "duloc/core/local_map.hpp"
#include "duloc/core/map_occupancy.hpp"
#include "duloc/core/prior_map.hpp"
#include "duloc/core/sweep_matcher.hpp"
#include "duloc/core/voxel_key.hpp"

namespace duloc::core {
namespace {

TEST(MapOccupancy, TellsTheVoxelsThatHoldMapPointsPerTile) {
  MapOccupancy occupancy;  // 0.5 m voxels, 50 m tiles
  occupancy.setTile(0, -1, {{10.1F, -3.2F, 1.4F}, {10.2F, -3.3F, 7.9F}, {60.0F, -3.0F, 1.0F}});
  EXPECT_TRUE(occupancy.occupied({10.4, -3.1, 1.1}));  // same voxel as the first point
  EXPECT_TRUE(occupancy.occupied({10.0, -3.4, 7.6}));
  EXPECT_FALSE(occupancy.occupied({10.6, -3.1, 1.1}));  // the next voxel in x
  EXPECT_FALSE(occupancy.occupied({10.1, -3.2, 4.0}));  // between the two heights
  EXPECT_FALSE(occupancy.occupied({60.0, -3.0, 1.0}));  // outside the tile's square: ignored
  EXPECT_FALSE(occupancy.occupied({10.1, 3.2, 1.4}));   // a tile not loaded
  EXPECT_EQ(occupancy.tileCount(), 1u);
  EXPECT_GT(occupancy.memoryBytes(), 0u);
  occupancy.removeTile(0, -1);
  EXPECT_FALSE(occupancy.occupied({10.1, -3.2, 1.4}));
  EXPECT_THROW(MapOccupancy(MapOccupancyParams{0.0, 50.0}), std::invalid_argument);
}

TEST(MapOccupancy, EveryMapPointReadsOccupiedWhereATileEdgeCutsAVoxel) {
  MapOccupancy occupancy(MapOccupancyParams{0.3, 50.0});  // 50 m is no whole number of 0.3 m voxels
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> x(-60.0F, 110.0F), y(-60.0F, 60.0F), z(-2.0F, 5.0F);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 20000; ++i) points.emplace_back(x(rng), y(rng), z(rng));
  for (const float edge : {-50.0F, 0.0F, 50.0F, 100.0F}) {  // on and just before each tile edge
    points.emplace_back(edge, edge / 2, 1.0F);
    points.emplace_back(std::nextafter(edge, -HUGE_VALF), std::nextafter(edge / 2, -HUGE_VALF),
                        1.0F);
  }
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<Eigen::Vector3f>> tiles;
  for (const Eigen::Vector3f& p : points)
    tiles[{cellIndex(p.x(), 50.0), cellIndex(p.y(), 50.0)}].push_back(p);
  for (const auto& [id, tile_points] : tiles) occupancy.setTile(id.first, id.second, tile_points);
  for (const Eigen::Vector3f& p : points)
    EXPECT_TRUE(occupancy.occupied(p.cast<double>())) << p.transpose();
}

/// Points of the rectangle spanned by `corner + a * u + b * v`, a in [0, len_u), b in [0, len_v).
std::vector<Eigen::Vector3d> patch(const Eigen::Vector3d& corner, const Eigen::Vector3d& u,
                                   double len_u, const Eigen::Vector3d& v, double len_v,
                                   double step, double offset) {
  std::vector<Eigen::Vector3d> points;
  for (double a = offset; a < len_u; a += step) {
    for (double b = offset; b < len_v; b += step) points.push_back(corner + a * u + b * v);
  }
  return points;
}

int unexplained(const std::map<CellIndex, ChangeEvidence>& e, CellIndex cell) {
  return e.count(cell) > 0 ? e.at(cell).prior_unexplained : 0;
}
int unoccupied(const std::map<CellIndex, ChangeEvidence>& e, CellIndex cell) {
  return e.count(cell) > 0 ? e.at(cell).prior_unoccupied : 0;
}

TEST(ChangeEvidence, ANewWallIsUnoccupiedAFenceTheMapHoldsWithoutPlanesIsNot) {
  const Eigen::Vector3d x_axis = Eigen::Vector3d::UnitX(), y_axis = Eigen::Vector3d::UnitY(),
                        z_axis = Eigen::Vector3d::UnitZ();
  // The prior map: flat ground (one plane per 1 m voxel) over x 0..20 m, y -10..10 m.
  PriorMap prior;
  std::vector<PriorPlane> planes;
  for (int ix = 0; ix < 20; ++ix) {
    for (int iy = -10; iy < 10; ++iy) {
      PriorPlane plane;
      plane.centroid =
          Eigen::Vector3f(static_cast<float>(ix) + 0.5F, static_cast<float>(iy) + 0.5F, 0.0F);
      plane.thickness = 0.01F;
      plane.planarity = 0.9F;
      plane.point_count = 50;
      planes.push_back(plane);
    }
  }
  prior.setTile(0, planes);
  // The world today: the ground, a new container wall at x = 12 m (cell (1, 0) of 10 m) and a fence
  // at x = 8 m (cell (0, -1)) that the survey mapped as points but no plane fits.
  const auto ground = patch({0, -10, 0}, x_axis, 20, y_axis, 20, 0.25, 0.0);
  const auto wall = patch({12, 2, 0.25}, y_axis, 4, z_axis, 2.4, 0.25, 0.0);
  const auto fence = patch({8, -6, 0.25}, y_axis, 4, z_axis, 1.6, 0.25, 0.0);
  LocalMap local;
  std::vector<Eigen::Vector3d> world = ground;
  world.insert(world.end(), wall.begin(), wall.end());
  world.insert(world.end(), fence.begin(), fence.end());
  local.insert(world, Eigen::Vector3d(10, 0, 1), 1);
  MapOccupancy occupancy;
  std::vector<Eigen::Vector3f> fence_points;
  for (const auto& p : patch({8, -6, 0.25}, y_axis, 4, z_axis, 1.6, 0.1, 0.05))
    fence_points.push_back(p.cast<float>());
  occupancy.setTile(0, -1, fence_points);

  // A sweep (lidar = map: the identity state) that sees all three, between the map's points.
  std::vector<TimedPoint> sweep;
  for (const auto* part : {&ground, &wall, &fence}) {
    for (const auto& p : *part)
      sweep.push_back({p + Eigen::Vector3d(0.0, 0.125, part == &ground ? 0.0 : 0.125), 0.0});
  }
  EstimatorParams params;  // 10 m evidence cells
  const State x;
  SweepMatcher without(params, &prior, &local, sweep, params.prior_gate);
  std::vector<PlaneMatch> matches;
  without.associate(x, matches);
  const auto plain = without.changeEvidence(x);
  SweepMatcher with(params, &prior, &local, sweep, params.prior_gate);
  with.setOccupancy(&occupancy);
  with.associate(x, matches);
  const auto evidence = with.changeEvidence(x);

  EXPECT_GT(unexplained(evidence, {1, 0}), 50);                            // the wall
  EXPECT_EQ(unoccupied(evidence, {1, 0}), unexplained(evidence, {1, 0}));  // the map never had it
  EXPECT_GT(unexplained(evidence, {0, -1}), 30);                           // the fence: no plane
  EXPECT_EQ(unoccupied(evidence, {0, -1}), 0);                             // but the map holds it
  EXPECT_EQ(unoccupied(plain, {0, -1}), unexplained(plain, {0, -1}));  // without the grid it counts
  EXPECT_EQ(unexplained(evidence, {0, 0}), 0);                         // ground only: explained
  EXPECT_GT(evidence.at({0, 0}).local_matched, 500);
}

}  // namespace
}  // namespace duloc::core
