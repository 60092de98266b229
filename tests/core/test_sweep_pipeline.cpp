// Sweep preprocessing, motion compensation (a distorted straight wall comes out straight) and the
// prior-map plane lookup.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "duloc/core/motion_compensation.hpp"
#include "duloc/core/prior_map.hpp"
#include "duloc/core/so3.hpp"
#include "duloc/core/sweep_preprocessing.hpp"

namespace duloc::core {
namespace {

TEST(SweepPreprocessing, DropsBadPointsAndThinsByVoxel) {
  LidarSweep sweep;
  for (int i = 0; i < 1000; ++i) {  // 1000 points within one 0.6 m voxel at 10 m
    sweep.points.push_back({10.0F + 0.0005F * static_cast<float>(i % 10), 0.1F, 0.1F, 10.0F, 3,
                            0.001F * static_cast<float>(i % 100)});
  }
  sweep.points.push_back({std::numeric_limits<float>::quiet_NaN(), 0.0F, 0.0F, 0.0F, 0, 0.01F});
  sweep.points.push_back({0.5F, 0.0F, 0.0F, 0.0F, 0, 0.01F});    // too near
  sweep.points.push_back({30.0F, 0.0F, 0.0F, 0.0F, 0, 5.0F});    // time far outside the sweep
  sweep.points.push_back({30.0F, 5.0F, 1.0F, 0.0F, 0, 0.099F});  // a second voxel
  const PreprocessedSweep out = preprocessSweep(sweep, PreprocessParams{});
  EXPECT_EQ(out.input_points, 1004u);
  EXPECT_EQ(out.non_finite, 1u);
  EXPECT_EQ(out.out_of_range, 1u);
  EXPECT_EQ(out.bad_time, 1u);
  EXPECT_EQ(out.points.size(), 2u);
  EXPECT_NEAR(out.end_time, 0.099, 1e-6);
}

/// What the thinning must keep, the slow way: per voxel the point nearest its centre (the first of
/// equals), voxels in the order first seen.
std::vector<Eigen::Vector3d> referenceThinning(const LidarSweep& sweep, double edge) {
  std::map<std::tuple<int, int, int>, std::pair<std::size_t, double>> kept;
  std::vector<std::tuple<int, int, int>> order;
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    const LidarPoint& p = sweep.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
        !(p.time >= 0.0F && p.time <= 0.2F))
      continue;
    const float r2 = p.x * p.x + p.y * p.y + p.z * p.z;
    if (r2 < 4.0F || r2 > 10000.0F) continue;
    const float inv = static_cast<float>(1.0 / edge);
    const float s[3] = {p.x * inv, p.y * inv, p.z * inv};
    const auto key =
        std::make_tuple(static_cast<int>(std::floor(s[0])), static_cast<int>(std::floor(s[1])),
                        static_cast<int>(std::floor(s[2])));
    const float d[3] = {s[0] - std::floor(s[0]) - 0.5F, s[1] - std::floor(s[1]) - 0.5F,
                        s[2] - std::floor(s[2]) - 0.5F};
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const auto found = kept.find(key);
    if (found == kept.end()) {
      kept.emplace(key, std::make_pair(i, d2));
      order.push_back(key);
    } else if (d2 < found->second.second) {
      found->second = {i, d2};
    }
  }
  std::vector<Eigen::Vector3d> points;
  for (const auto& key : order) {
    const LidarPoint& p = sweep.points[kept[key].first];
    points.emplace_back(p.x, p.y, p.z);
  }
  return points;
}

TEST(SweepPreprocessing, KeepsWhatTheReferenceThinningKeepsOnARandomSweep) {
  // Runs of returns in one voxel (as along a scan line), voxels revisited later, and bad points.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> coordinate(-60.0F, 60.0F);
  std::uniform_real_distribution<float> jitter(-0.4F, 0.4F);
  std::uniform_real_distribution<float> time(-0.01F, 0.21F);
  LidarSweep sweep;
  std::vector<Eigen::Vector3f> anchors;
  for (int run = 0; run < 9000; ++run) {  // enough voxels to grow the table twice
    const bool revisit = !anchors.empty() && run % 3 == 0;
    const Eigen::Vector3f anchor =
        revisit ? anchors[rng() % anchors.size()]
                : Eigen::Vector3f(coordinate(rng), coordinate(rng), 0.1F * coordinate(rng));
    anchors.push_back(anchor);
    const auto ring =
        static_cast<std::uint16_t>(rng() % 80);  // rings beyond 64 share a cache entry
    for (int i = 0; i < 1 + static_cast<int>(rng() % 12); ++i) {
      sweep.points.push_back({anchor.x() + jitter(rng), anchor.y() + jitter(rng),
                              anchor.z() + jitter(rng), 1.0F, ring, time(rng)});
    }
    if (run % 97 == 0)
      sweep.points.push_back({std::numeric_limits<float>::infinity(), 0.0F, 1.0F, 1.0F, 0, 0.05F});
    if (run % 89 == 0) sweep.points.push_back({1e30F, 0.0F, 1.0F, 1.0F, 0, 0.05F});
  }
  for (const double edge : {1.3, 2.1}) {
    PreprocessParams params;
    params.voxel_size = edge;
    const PreprocessedSweep out = preprocessSweep(sweep, params);
    const std::vector<Eigen::Vector3d> expected = referenceThinning(sweep, edge);
    ASSERT_EQ(out.points.size(), expected.size()) << "edge " << edge;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      ASSERT_EQ(out.points[i].p_lidar, expected[i]) << "point " << i << ", edge " << edge;
    }
    EXPECT_GT(out.non_finite, 0u);
    EXPECT_GT(out.bad_time, 0u);
    EXPECT_GT(out.out_of_range, 0u);
    EXPECT_EQ(out.input_points, sweep.points.size());
  }
}

TEST(SweepPreprocessing, KeepsTheNearerOfTwoReturnsInEachOfManyVoxels) {
  // Far more voxels than sweeps of these sizes usually fill: the voxel table grows on the way.
  const float edge = 1.3F;
  PreprocessParams params;
  params.voxel_size = edge;
  params.max_range = 1000.0;
  // As a fused sweep interleaves lasers: 7 rings at a time, each ring's far return in its voxel,
  // then their nearer ones.
  constexpr int kRings = 7;
  for (int columns = 4; columns <= 64; columns += 4) {
    LidarSweep sweep;
    std::vector<float> kept_x;
    for (int ix = 3; ix < 3 + columns; ++ix) {
      for (int iy = -63; iy < 63; iy += kRings) {
        for (const float offset : {0.3F, 0.1F}) {
          for (int r = 0; r < kRings; ++r) {
            const float cx = (static_cast<float>(ix) + 0.5F) * edge;
            const float cy = (static_cast<float>(iy + r) + 0.5F) * edge;
            const auto ring = static_cast<std::uint16_t>(r);
            sweep.points.push_back({cx + offset, cy, 0.5F * edge, 1.0F, ring, 0.05F});
            if (offset < 0.2F) kept_x.push_back(cx + offset);  // nearer the centre: kept
          }
        }
      }
    }
    const PreprocessedSweep out = preprocessSweep(sweep, params);
    ASSERT_EQ(out.points.size(), kept_x.size()) << columns << " columns";
    for (std::size_t i = 0; i < out.points.size(); ++i) {
      ASSERT_EQ(out.points[i].p_lidar.x(), static_cast<double>(kept_x[i])) << "voxel " << i;
    }
  }
}

/// A wall of points every 5 cm, 40 m x 10 m at x = 20 m: thinned, ~ (40 / edge) x (10 / edge)
/// points.
LidarSweep denseWall() {
  LidarSweep sweep;
  for (int iy = -400; iy < 400; ++iy) {
    for (int iz = -100; iz < 100; ++iz) {
      sweep.points.push_back(
          {20.0F, 0.05F * static_cast<float>(iy), 0.05F * static_cast<float>(iz), 1.0F, 0, 0.05F});
    }
  }
  return sweep;
}

TEST(SweepPreprocessing, PointBudgetCoarsensTheVoxelsUntilTheSweepFits) {
  PreprocessParams params;
  params.max_points = 100;
  const LidarSweep wall = denseWall();
  double edge = params.voxel_size;
  std::size_t points = 0;
  for (int sweep = 0; sweep < 12; ++sweep) {
    PreprocessParams used = params;
    used.voxel_size = edge;
    points = preprocessSweep(wall, used).points.size();
    edge = nextVoxelSize(edge, points, params);
  }
  EXPECT_GT(edge, params.voxel_size);
  EXPECT_LE(edge, params.max_voxel_size);
  EXPECT_LE(points, params.max_points * 6 / 5);  // a soft budget: edges quantise the count
  EXPECT_GE(points, params.max_points / 2);
  // A sparse scene brings the edge back down to voxel_size, never below.
  EXPECT_DOUBLE_EQ(nextVoxelSize(params.voxel_size, 10, params), params.voxel_size);
  double shrinking = params.max_voxel_size;
  for (int i = 0; i < 20; ++i) shrinking = nextVoxelSize(shrinking, 10, params);
  EXPECT_DOUBLE_EQ(shrinking, params.voxel_size);
  // No budget: always voxel_size; never beyond max_voxel_size.
  params.max_points = 0;
  EXPECT_DOUBLE_EQ(nextVoxelSize(2.0, 1000000, params), params.voxel_size);
  params.max_points = 1;
  EXPECT_DOUBLE_EQ(nextVoxelSize(params.max_voxel_size, 1000000, params), params.max_voxel_size);
}

TEST(MotionCompensation, RestoresAStraightWall) {
  State x0;
  x0.v_map = Eigen::Vector3d(6.0, 0.0, 0.0);
  x0.w_imu = Eigen::Vector3d(0.0, 0.0, 0.5);  // turning while it scans: the worst distortion
  const Eigen::Isometry3d T_imu_lidar(Eigen::Translation3d(0.6, -0.2, -0.35));
  const StampNs t0 = 1'000'000'000;
  StateHistory history;
  State x = x0;
  for (int k = 0; k <= 11; ++k) {
    history.push(t0 + k * 10'000'000, x, PropagationMode::kConstantVelocity);
    x = predictState(x, 0.01, PropagationMode::kConstantVelocity);
  }
  // Points on the wall y = 10 m, each seen from the pose at its own time.
  std::vector<TimedPoint> points;
  for (int j = 0; j < 100; ++j) {
    const double t = 0.001 * j;
    const Eigen::Isometry3d T_map_lidar = history.poseAt(t0 + fromSeconds(t)) * T_imu_lidar;
    const Eigen::Vector3d p_map(-5.0 + 0.3 * j, 10.0, 0.5 + 0.01 * j);
    points.push_back({T_map_lidar.inverse() * p_map, t});
  }
  const StampNs t_end = t0 + fromSeconds(0.099);
  const Eigen::Isometry3d T_map_lidar_end = history.poseAt(t_end) * T_imu_lidar;
  double distorted = 0.0;
  for (const TimedPoint& point : points)
    distorted = std::max(distorted, std::abs((T_map_lidar_end * point.p_lidar).y() - 10.0));
  deskewToSweepEnd(points, t0, t_end, history, T_imu_lidar);
  double deskewed = 0.0;
  for (const TimedPoint& point : points)
    deskewed = std::max(deskewed, std::abs((T_map_lidar_end * point.p_lidar).y() - 10.0));
  EXPECT_GT(distorted, 0.1) << "the test sweep is not distorted";
  EXPECT_LT(deskewed, 1e-6);
}

TEST(PriorMap, FindsTheNearestUsablePlaneAndForgetsRemovedTiles) {
  PriorMap map;
  PriorPlane ground;
  ground.centroid = Eigen::Vector3f(0.5F, 0.5F, 0.02F);
  ground.normal = Eigen::Vector3f::UnitZ();
  ground.planarity = 0.9F;
  ground.point_count = 40;
  ground.thickness = 0.02F;
  PriorPlane rough = ground;
  rough.centroid = Eigen::Vector3f(1.5F, 0.5F, 0.02F);
  rough.planarity = 0.05F;  // a bush: not a plane
  map.setTile(7, {ground, rough});
  EXPECT_EQ(map.planeCount(), 1u);
  const auto match = map.findPlane(Eigen::Vector3d(0.7, 0.4, 0.1));
  ASSERT_TRUE(match.has_value());
  EXPECT_EQ(match->tile_tag, 7);
  EXPECT_NEAR(match->plane.normal.dot(Eigen::Vector3d(0.7, 0.4, 0.1) - match->plane.point), 0.08,
              1e-6);
  EXPECT_TRUE(
      map.findPlane(Eigen::Vector3d(0.9, 0.9, 0.6)).has_value());  // neighbouring voxel above
  EXPECT_FALSE(map.findPlane(Eigen::Vector3d(1.7, 0.5, 0.0)).has_value())
      << "the rough plane was kept";
  EXPECT_FALSE(map.findPlane(Eigen::Vector3d(5.0, 5.0, 0.0)).has_value());
  map.removeTile(7);
  EXPECT_FALSE(map.findPlane(Eigen::Vector3d(0.7, 0.4, 0.1)).has_value());
}

}  // namespace
}  // namespace duloc::core
