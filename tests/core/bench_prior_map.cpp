// Prior-map benchmark: the plane look-up cost as the loaded map grows. Tiles of 50 m x 50 m hold
// synthetic planes (ground every 1 m voxel, container walls every 13 m); the queries are a sweep-
// like set of points around one vehicle. The look-up must cost the same whatever the map size:
// only the points per sweep may set the time.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "duloc/core/prior_map.hpp"

namespace duloc::core {
namespace {

constexpr double kTileSize = 50.0;  // [m]

std::vector<PriorPlane> tilePlanes(int ix, int iy) {
  std::vector<PriorPlane> planes;
  PriorPlane plane;
  plane.planarity = 0.9f;
  plane.point_count = 20;
  plane.thickness = 0.02f;
  for (int x = 0; x < 50; ++x) {
    for (int y = 0; y < 50; ++y) {
      plane.centroid = Eigen::Vector3f(static_cast<float>(ix * kTileSize + x + 0.5),
                                       static_cast<float>(iy * kTileSize + y + 0.5), 0.02f);
      plane.normal = Eigen::Vector3f::UnitZ();
      planes.push_back(plane);
      if (y % 13 == 0) {  // a wall along x, 5 voxels high
        for (int z = 0; z < 5; ++z) {
          plane.centroid = Eigen::Vector3f(static_cast<float>(ix * kTileSize + x + 0.5),
                                           static_cast<float>(iy * kTileSize + y + 0.5),
                                           static_cast<float>(z) + 0.5f);
          plane.normal = Eigen::Vector3f::UnitY();
          planes.push_back(plane);
        }
      }
    }
  }
  return planes;
}

/// A square of side x side tiles around the origin.
PriorMap squareMap(int side) {
  PriorMap map;
  std::int32_t tag = 0;
  for (int ix = -side / 2; ix < side - side / 2; ++ix) {
    for (int iy = -side / 2; iy < side - side / 2; ++iy) map.setTile(tag++, tilePlanes(ix, iy));
  }
  return map;
}

std::vector<Eigen::Vector3d> sweepQueries() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  std::uniform_real_distribution<double> range(2.0, 60.0);
  std::uniform_real_distribution<double> height(0.0, 4.0);
  std::vector<Eigen::Vector3d> points(3000);
  for (auto& p : points) {
    const double a = angle(rng);
    const double r = range(rng);
    p = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), height(rng) < 2.0 ? 0.05 : height(rng));
  }
  return points;
}

void BM_PriorFindPlane(benchmark::State& state) {
  const PriorMap map = squareMap(static_cast<int>(state.range(0)));
  const std::vector<Eigen::Vector3d> queries = sweepQueries();
  std::size_t found = 0;
  for (auto _ : state) {
    for (const auto& q : queries) found += map.findPlane(q).has_value() ? 1 : 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * queries.size()));
  state.counters["tiles"] = static_cast<double>(state.range(0) * state.range(0));
  state.counters["planes"] = static_cast<double>(map.planeCount());
  state.counters["map_MB"] = static_cast<double>(map.memoryBytes()) / 1e6;
  state.counters["found_share"] =
      static_cast<double>(found) / static_cast<double>(state.iterations() * queries.size());
}
BENCHMARK(BM_PriorFindPlane)->Arg(2)->Arg(6)->Arg(12)->Arg(24)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace duloc::core

BENCHMARK_MAIN();
