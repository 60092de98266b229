// Local-map benchmark: the voxel-hash LocalMap against nanoflann's KDTreeSingleIndexDynamicAdaptor
// on a synthetic street (ground, side walls, container rows, pallets) scanned by a 32-ring LiDAR
// along a 150 m path, 300 sweeps thinned to ~2000 points each as the estimator feeds them.
// Measures per-sweep insertion, per-query 5-NN, a whole estimator-like sweep, memory and, for
// the LocalMap settings, how many queries get a plane and how well its normal matches the truth.
#include <benchmark/benchmark.h>

// nanoflann 1.4 copies a tree with an unset bounding box when it creates its empty sub-trees;
// harmless (it is set when a tree is built) but GCC's flow analysis flags it at -O3.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <nanoflann.hpp>
#pragma GCC diagnostic pop

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <unordered_set>

#include "duloc/common/angles.hpp"
#include "duloc/core/local_map.hpp"
#include "duloc/core/local_map_plane.hpp"

namespace duloc::core {
namespace {

constexpr std::size_t kSweeps = 300;
constexpr std::size_t kQuerySweep = 150;  // queries: this sweep against the map of the ones before
constexpr std::size_t kNeighbours = 5;
constexpr double kMaxNeighbourDistance = 1.0;  // [m] as the estimator asks

struct Box {
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
};

struct Street {
  std::vector<Box> boxes;
  double wall_y = 16.0;      ///< walls at y = +-wall_y [m]
  double wall_height = 8.0;  ///< [m]
};

Street makeStreet(std::mt19937& rng) {
  Street street;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double x = -100.0; x < 260.0; x += 13.0) {
    for (const double y : {-11.5, 8.5}) {  // a row of 12 m containers each side, one or two high
      if (u(rng) < 0.25) continue;
      const double height = u(rng) < 0.5 ? 2.6 : 5.2;
      street.boxes.push_back(
          {Eigen::Vector3d(x, y, 0.0), Eigen::Vector3d(x + 12.0, y + 2.5, height)});
    }
  }
  for (int i = 0; i < 60; ++i) {  // pallets and barriers off the driving lane
    const double x = -100.0 + 360.0 * u(rng);
    const double y = (u(rng) < 0.5 ? -1.0 : 1.0) * (3.5 + 3.5 * u(rng));
    street.boxes.push_back(
        {Eigen::Vector3d(x, y, 0.0), Eigen::Vector3d(x + 1.2, y + 1.0, 0.4 + u(rng))});
  }
  return street;
}

/// Ray against an axis-aligned box (slab test): entry distance and the entry face's normal.
std::optional<std::pair<double, Eigen::Vector3d>> hitBox(const Box& b, const Eigen::Vector3d& o,
                                                         const Eigen::Vector3d& d) {
  double t_in = 0.0;
  double t_out = 1e9;
  int axis = -1;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return std::nullopt;
      continue;
    }
    double t0 = (b.lo[a] - o[a]) / d[a];
    double t1 = (b.hi[a] - o[a]) / d[a];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_in) {
      t_in = t0;
      axis = a;
    }
    t_out = std::min(t_out, t1);
    if (t_in > t_out) return std::nullopt;
  }
  if (axis < 0) return std::nullopt;  // the origin is inside
  return std::make_pair(t_in, Eigen::Vector3d::Unit(axis));
}

/// The nearest surface along the ray within max_range: distance and the surface normal.
std::optional<std::pair<double, Eigen::Vector3d>> castRay(const Street& s, const Eigen::Vector3d& o,
                                                          const Eigen::Vector3d& d,
                                                          double max_range) {
  std::optional<std::pair<double, Eigen::Vector3d>> best;
  const auto consider = [&](double t, const Eigen::Vector3d& n) {
    if (t > 0.0 && t <= max_range && (!best || t < best->first)) best = std::make_pair(t, n);
  };
  if (d.z() < 0.0) consider(-o.z() / d.z(), Eigen::Vector3d::UnitZ());
  if (std::abs(d.y()) > 1e-9) {
    const double t = ((d.y() > 0.0 ? s.wall_y : -s.wall_y) - o.y()) / d.y();
    const double z = o.z() + t * d.z();
    if (z >= 0.0 && z <= s.wall_height) consider(t, Eigen::Vector3d::UnitY());
  }
  for (const Box& b : s.boxes) {
    if (b.hi.x() < o.x() - max_range || b.lo.x() > o.x() + max_range) continue;
    if (const auto hit = hitBox(b, o, d)) consider(hit->first, hit->second);
  }
  return best;
}

struct Sweep {
  Eigen::Vector3d p_map_vehicle = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> points;   ///< registered, in `map`
  std::vector<Eigen::Vector3d> normals;  ///< the true normal of each point's surface
};

/// 32 rings from -25 to +15 deg, 720 azimuths, 2 cm range noise, 80 m range, then thinned on a
/// 1.1 m grid (one point per cell) like the estimator's downsampling: ~2000 points per sweep.
std::vector<Sweep> scanStreet(const Street& street, std::mt19937& rng) {
  std::normal_distribution<double> range_noise(0.0, 0.02);
  std::vector<Sweep> sweeps(kSweeps);
  for (std::size_t i = 0; i < kSweeps; ++i) {
    Sweep& sweep = sweeps[i];
    const double x = 0.5 * static_cast<double>(i);  // 5 m/s at 10 Hz
    sweep.p_map_vehicle = Eigen::Vector3d(x, 1.5 * std::sin(0.02 * x), 2.0);
    const double yaw = 0.03 * std::cos(0.02 * x);
    std::unordered_set<std::uint64_t> cells;
    for (int ring = 0; ring < 32; ++ring) {
      const double elevation = degToRad(-25.0 + 40.0 * ring / 31.0);
      for (int step = 0; step < 720; ++step) {
        const double azimuth = yaw + 2.0 * M_PI * (step + 0.37 * ring) / 720.0;
        const Eigen::Vector3d d(std::cos(elevation) * std::cos(azimuth),
                                std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
        const auto hit = castRay(street, sweep.p_map_vehicle, d, 80.0);
        if (!hit || hit->first < 1.0) continue;
        const Eigen::Vector3d p = sweep.p_map_vehicle + (hit->first + range_noise(rng)) * d;
        const Eigen::Vector3d cell = (p / 1.1).array().floor();
        if (!cells
                 .insert(packVoxelKey(VoxelKey{static_cast<std::int32_t>(cell.x()),
                                               static_cast<std::int32_t>(cell.y()),
                                               static_cast<std::int32_t>(cell.z())}))
                 .second) {
          continue;
        }
        sweep.points.push_back(p);
        sweep.normals.push_back(hit->second);
      }
    }
  }
  return sweeps;
}

const std::vector<Sweep>& streetSweeps() {
  static const std::vector<Sweep> sweeps = [] {
    std::mt19937 rng(2024);
    const Street street = makeStreet(rng);
    return scanStreet(street, rng);
  }();
  return sweeps;
}

LocalMapParams paramsOf(const benchmark::State& state) {
  LocalMapParams params;
  params.voxel_size = static_cast<double>(state.range(0)) * 1e-3;
  params.min_point_spacing = static_cast<double>(state.range(1)) * 1e-3;
  params.max_points_per_voxel = static_cast<std::size_t>(state.range(2));
  return params;
}

void buildMap(LocalMap& map, std::size_t sweeps) {
  for (std::size_t i = 0; i < sweeps; ++i) {
    map.insert(streetSweeps()[i].points, streetSweeps()[i].p_map_vehicle, i);
  }
}

double meanPointsPerSweep() {
  double n = 0.0;
  for (const Sweep& s : streetSweeps()) n += static_cast<double>(s.points.size());
  return n / static_cast<double>(kSweeps);
}

// ---- LocalMap ------------------------------------------------------------------------------

void BM_LocalMapInsertSweep(benchmark::State& state) {
  const auto& sweeps = streetSweeps();
  LocalMap map(paramsOf(state));
  std::size_t i = 0;
  for (auto _ : state) {
    if (i == kSweeps) {
      state.PauseTiming();
      map.clear();
      i = 0;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(map.insert(sweeps[i].points, sweeps[i].p_map_vehicle, i));
    ++i;
  }
  LocalMap full(paramsOf(state));
  buildMap(full, kSweeps);
  state.counters["points_per_sweep"] = meanPointsPerSweep();
  state.counters["map_points"] = static_cast<double>(full.size());
  state.counters["map_voxels"] = static_cast<double>(full.voxelCount());
  state.counters["memory_mb"] = static_cast<double>(full.memoryBytes()) / 1e6;
}

void BM_LocalMapQuery5NN(benchmark::State& state) {
  LocalMap map(paramsOf(state));
  buildMap(map, kQuerySweep);
  const Sweep& queries = streetSweeps()[kQuerySweep];
  std::vector<Eigen::Vector3d> neighbours;
  std::size_t q = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        map.nearest(queries.points[q], kNeighbours, kMaxNeighbourDistance, neighbours));
    if (++q == queries.points.size()) q = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  // Plane quality against the surfaces the points came from.
  std::size_t planes = 0;
  double error_deg = 0.0;
  for (std::size_t j = 0; j < queries.points.size(); ++j) {
    if (map.nearest(queries.points[j], kNeighbours, kMaxNeighbourDistance, neighbours) <
        kNeighbours)
      continue;
    const auto fit = fitPlane(neighbours);
    if (!fit) continue;
    ++planes;
    error_deg +=
        radToDeg(std::acos(std::min(1.0, std::abs(fit->plane.normal.dot(queries.normals[j])))));
  }
  state.counters["plane_ratio"] =
      static_cast<double>(planes) / static_cast<double>(queries.points.size());
  state.counters["normal_err_deg"] = planes > 0 ? error_deg / static_cast<double>(planes) : 0.0;
  state.counters["map_points"] = static_cast<double>(map.size());
}

/// The plane fit alone, on the neighbourhoods of the query sweep.
void BM_FitPlane(benchmark::State& state) {
  LocalMap map;
  buildMap(map, kQuerySweep);
  std::vector<std::vector<Eigen::Vector3d>> neighbourhoods;
  std::vector<Eigen::Vector3d> neighbours;
  for (const Eigen::Vector3d& p : streetSweeps()[kQuerySweep].points) {
    if (map.nearest(p, kNeighbours, kMaxNeighbourDistance, neighbours) == kNeighbours) {
      neighbourhoods.push_back(neighbours);
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fitPlane(neighbourhoods[i]));
    if (++i == neighbourhoods.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

/// What the estimator does per sweep: 5-NN and a plane for every point, then the insertion.
void BM_LocalMapEstimatorSweep(benchmark::State& state) {
  const auto& sweeps = streetSweeps();
  LocalMap map(paramsOf(state));
  buildMap(map, kQuerySweep);
  std::vector<Eigen::Vector3d> neighbours;
  std::size_t i = kQuerySweep;
  for (auto _ : state) {
    if (i == kSweeps) {
      state.PauseTiming();
      map.clear();
      buildMap(map, kQuerySweep);
      i = kQuerySweep;
      state.ResumeTiming();
    }
    std::size_t planes = 0;
    for (const Eigen::Vector3d& p : sweeps[i].points) {
      if (map.nearest(p, kNeighbours, kMaxNeighbourDistance, neighbours) == kNeighbours &&
          fitPlane(neighbours)) {
        ++planes;
      }
    }
    benchmark::DoNotOptimize(planes);
    benchmark::DoNotOptimize(map.insert(sweeps[i].points, sweeps[i].p_map_vehicle, i));
    ++i;
  }
}

// ---- nanoflann baseline --------------------------------------------------------------------

struct Cloud {
  std::vector<std::array<float, 3>> points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][dim]; }
  template <class Bbox>
  bool kdtree_get_bbox(Bbox&) const {
    return false;
  }
};
using KdTree =
    nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>, Cloud,
                                               3>;

std::array<float, 3> toFloat(const Eigen::Vector3d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}

void addToTree(Cloud& cloud, KdTree& tree, const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return;
  const std::size_t start = cloud.points.size();
  for (const Eigen::Vector3d& p : points) cloud.points.push_back(toFloat(p));
  tree.addPoints(static_cast<std::uint32_t>(start),
                 static_cast<std::uint32_t>(cloud.points.size() - 1));
}

/// 5-NN within the radius: nanoflann's k-NN, then the far ones dropped.
std::size_t treeNearest(const KdTree& tree, const Eigen::Vector3d& q, std::size_t k, double radius,
                        std::array<std::size_t, kNeighbours>& idx,
                        std::array<float, kNeighbours>& d2) {
  nanoflann::KNNResultSet<float> result(k);
  result.init(idx.data(), d2.data());
  const std::array<float, 3> qf = toFloat(q);
  tree.findNeighbors(result, qf.data(), nanoflann::SearchParams());
  std::size_t n = result.size();
  while (n > 0 && d2[n - 1] > static_cast<float>(radius * radius)) --n;
  return n;
}

std::size_t treeMemoryBytes(const Cloud& cloud, const KdTree& tree) {
  std::size_t bytes =
      cloud.points.capacity() * sizeof(cloud.points[0]) + cloud.points.size() * sizeof(int);
  for (const auto& index : tree.getAllIndices()) {
    bytes += index.pool.usedMemory + index.pool.wastedMemory +
             index.vAcc.capacity() * sizeof(std::size_t);
  }
  return bytes;
}

/// The points the LocalMap (default settings) stores from each sweep: the same content for the
/// tree.
const std::vector<std::vector<Eigen::Vector3d>>& acceptedPerSweep() {
  static const std::vector<std::vector<Eigen::Vector3d>> accepted = [] {
    std::vector<std::vector<Eigen::Vector3d>> out;
    LocalMap map;
    for (std::size_t i = 0; i < kSweeps; ++i) {
      std::vector<Eigen::Vector3d> kept;
      for (const Eigen::Vector3d& p : streetSweeps()[i].points) {
        if (map.insert({p}, streetSweeps()[i].p_map_vehicle, i).added == 1) kept.push_back(p);
      }
      out.push_back(std::move(kept));
    }
    return out;
  }();
  return accepted;
}

/// A dynamic k-d tree with its point storage (the tree keeps a reference to it).
struct TreeMap {
  std::unique_ptr<Cloud> cloud = std::make_unique<Cloud>();
  std::unique_ptr<KdTree> tree =
      std::make_unique<KdTree>(3, *cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  void add(const std::vector<Eigen::Vector3d>& points) { addToTree(*cloud, *tree, points); }
};

/// Insertion of the points the voxel map kept (no spacing test: the tree's best case).
void BM_KdTreeInsertSweep(benchmark::State& state) {
  const auto& accepted = acceptedPerSweep();
  auto map = std::make_unique<TreeMap>();
  std::size_t i = 0;
  for (auto _ : state) {
    if (i == kSweeps) {
      state.PauseTiming();
      map = std::make_unique<TreeMap>();
      i = 0;
      state.ResumeTiming();
    }
    map->add(accepted[i++]);
  }
  TreeMap full;
  for (const auto& points : accepted) full.add(points);
  state.counters["map_points"] = static_cast<double>(full.cloud->points.size());
  state.counters["memory_mb"] = static_cast<double>(treeMemoryBytes(*full.cloud, *full.tree)) / 1e6;
}

/// Insertion of the raw sweep with the spacing rule done by a 1-NN query per point, as a k-d tree
/// local map has to (ikd-Tree does the like with a box search).
void BM_KdTreeInsertSweepWithSpacing(benchmark::State& state) {
  const auto& sweeps = streetSweeps();
  const double spacing = LocalMapParams{}.min_point_spacing;
  auto map = std::make_unique<TreeMap>();
  std::vector<Eigen::Vector3d> kept;
  std::array<std::size_t, kNeighbours> idx{};
  std::array<float, kNeighbours> d2{};
  std::size_t i = 0;
  for (auto _ : state) {
    if (i == kSweeps) {
      state.PauseTiming();
      map = std::make_unique<TreeMap>();
      i = 0;
      state.ResumeTiming();
    }
    kept.clear();
    for (const Eigen::Vector3d& p : sweeps[i].points) {
      if (treeNearest(*map->tree, p, 1, spacing, idx, d2) == 0) kept.push_back(p);
    }
    map->add(kept);
    ++i;
  }
}

void BM_KdTreeQuery5NN(benchmark::State& state) {
  LocalMap map;
  buildMap(map, kQuerySweep);
  TreeMap trees;  // the same content, grown sweep-sized chunk by chunk
  const std::vector<Eigen::Vector3d> content = map.points();
  for (std::size_t start = 0; start < content.size(); start += 2000) {
    trees.add(
        {content.begin() + static_cast<std::ptrdiff_t>(start),
         content.begin() + static_cast<std::ptrdiff_t>(std::min(start + 2000, content.size()))});
  }
  const KdTree& tree = *trees.tree;
  const Sweep& queries = streetSweeps()[kQuerySweep];
  std::array<std::size_t, kNeighbours> idx{};
  std::array<float, kNeighbours> d2{};
  std::size_t q = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        treeNearest(tree, queries.points[q], kNeighbours, kMaxNeighbourDistance, idx, d2));
    if (++q == queries.points.size()) q = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  // Both are exact: count the queries where the k-th distance differs.
  std::vector<double> map_d2;
  std::vector<Eigen::Vector3d> neighbours;
  std::size_t mismatches = 0;
  for (const Eigen::Vector3d& p : queries.points) {
    const std::size_t a = map.nearest(p, kNeighbours, kMaxNeighbourDistance, neighbours, &map_d2);
    const std::size_t b = treeNearest(tree, p, kNeighbours, kMaxNeighbourDistance, idx, d2);
    if (a != b || (a > 0 && std::abs(map_d2[a - 1] - static_cast<double>(d2[b - 1])) > 1e-4))
      ++mismatches;
  }
  state.counters["mismatches"] = static_cast<double>(mismatches);
  state.counters["map_points"] = static_cast<double>(trees.cloud->points.size());
}

// Settings: voxel [mm], spacing [mm], points per voxel. The first is LocalMapParams' default;
// {500, 100, 20} is close to faster-lio's iVox (0.5 m voxels).
void localMapSettings(benchmark::internal::Benchmark* b) {
  b->ArgNames({"voxel_mm", "spacing_mm", "max_pts"});
  b->Args({1000, 200, 30})->Args({1000, 300, 15})->Args({1000, 100, 60})->Args({750, 150, 25});
  b->Args({500, 100, 20})->Args({500, 200, 10})->Args({250, 100, 10});
}

BENCHMARK(BM_LocalMapInsertSweep)->Apply(localMapSettings)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LocalMapQuery5NN)->Apply(localMapSettings);
BENCHMARK(BM_FitPlane);
BENCHMARK(BM_LocalMapEstimatorSweep)->Apply(localMapSettings)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KdTreeInsertSweep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KdTreeInsertSweepWithSpacing)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KdTreeQuery5NN);

}  // namespace
}  // namespace duloc::core

BENCHMARK_MAIN();
