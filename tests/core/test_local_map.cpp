// The local map's voxel hash: k-NN equals brute force within the promised radius, the spacing and
// per-voxel capacity rules hold, and capacity, range and age eviction bound the map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <unordered_map>

#include "duloc/core/local_map.hpp"

namespace duloc::core {
namespace {

std::vector<Eigen::Vector3d> randomPoints(std::size_t n, const Eigen::Vector3d& lo,
                                          const Eigen::Vector3d& hi, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> points(n);
  for (Eigen::Vector3d& p : points) {
    p = lo + Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).cwiseProduct(hi - lo);
  }
  return points;
}

/// The k nearest of `cloud` within radius, sorted, by exhaustive search: the reference answer.
std::vector<double> bruteForceSquaredDistances(const std::vector<Eigen::Vector3d>& cloud,
                                               const Eigen::Vector3d& q, std::size_t k,
                                               double radius) {
  std::vector<double> d2;
  for (const Eigen::Vector3d& p : cloud) {
    const double d = (p - q).squaredNorm();
    if (d <= radius * radius) d2.push_back(d);
  }
  std::sort(d2.begin(), d2.end());
  if (d2.size() > k) d2.resize(k);
  return d2;
}

struct BruteForceCase {
  double voxel_size;
  double search_radius;
};

class LocalMapBruteForce : public ::testing::TestWithParam<BruteForceCase> {};

TEST_P(LocalMapBruteForce, NearestEqualsExhaustiveSearchWithinRadius) {
  LocalMapParams params;
  params.voxel_size = GetParam().voxel_size;
  params.max_search_radius = GetParam().search_radius;
  params.min_point_spacing = 0.0;
  params.max_points_per_voxel = 256;
  LocalMap map(params);
  std::mt19937 rng(7);
  const Eigen::Vector3d lo(-3.0, 1000.0, -1.0);  // off the origin: voxel-local storage must hold up
  const Eigen::Vector3d hi(3.0, 1006.0, 2.0);
  const auto inserted = randomPoints(12000, lo, hi, rng);
  const LocalMapInsertStats stats = map.insert(inserted, lo, 0);
  ASSERT_EQ(stats.added, inserted.size());
  ASSERT_EQ(map.size(), inserted.size());
  const std::vector<Eigen::Vector3d> stored = map.points();
  ASSERT_EQ(stored.size(), inserted.size());

  std::vector<Eigen::Vector3d> neighbours;
  std::vector<double> d2;
  const auto queries = randomPoints(300, lo - Eigen::Vector3d::Constant(0.5),
                                    hi + Eigen::Vector3d::Constant(0.5), rng);
  std::size_t total_found = 0;
  for (const Eigen::Vector3d& q : queries) {
    for (const std::size_t k : {std::size_t{1}, std::size_t{5}, std::size_t{17}}) {
      for (const double max_distance : {0.2, 0.45, 2.0}) {
        const double radius = std::min(max_distance, params.max_search_radius);
        const std::vector<double> expected = bruteForceSquaredDistances(stored, q, k, radius);
        const std::size_t found = map.nearest(q, k, max_distance, neighbours, &d2);
        ASSERT_EQ(found, expected.size()) << "k " << k << " r " << radius;
        ASSERT_EQ(neighbours.size(), found);
        ASSERT_EQ(d2.size(), found);
        for (std::size_t i = 0; i < found; ++i) {
          EXPECT_NEAR(d2[i], expected[i], 1e-6) << "rank " << i;
          EXPECT_NEAR((neighbours[i] - q).squaredNorm(), d2[i], 1e-12);
          if (i > 0) {
            EXPECT_LE(d2[i - 1], d2[i]);
          }
        }
        total_found += found;
      }
    }
  }
  EXPECT_GT(total_found, 1000u);  // the queries did reach points
}

INSTANTIATE_TEST_SUITE_P(VoxelAndRadius, LocalMapBruteForce,
                         ::testing::Values(BruteForceCase{0.5, 0.5}, BruteForceCase{0.5, 1.0},
                                           BruteForceCase{0.3, 1.0}, BruteForceCase{1.0, 0.4},
                                           BruteForceCase{1.0, 1.0},      // the defaults
                                           BruteForceCase{0.15, 1.05}));  // 7 rings: blocks 2 away

TEST(LocalMap, NearestOnEmptyMapAndZeroRadiusFindsNothing) {
  LocalMap map;
  std::vector<Eigen::Vector3d> neighbours{Eigen::Vector3d::Ones()};
  EXPECT_EQ(map.nearest(Eigen::Vector3d::Zero(), 5, 1.0, neighbours), 0u);
  EXPECT_TRUE(neighbours.empty());
  map.insert({Eigen::Vector3d(0.1, 0.1, 0.1)}, Eigen::Vector3d::Zero(), 0);
  EXPECT_EQ(map.nearest(Eigen::Vector3d::Zero(), 5, 1.0, neighbours), 1u);
  EXPECT_EQ(map.nearest(Eigen::Vector3d::Zero(), 5, 0.0, neighbours), 0u);
  EXPECT_EQ(map.nearest(Eigen::Vector3d::Zero(), 0, 1.0, neighbours), 0u);
  EXPECT_THROW(map.nearest(Eigen::Vector3d::Zero(), LocalMap::kMaxNeighbours + 1, 1.0, neighbours),
               std::invalid_argument);
}

TEST(LocalMap, SpacingRuleKeepsPointsOfAVoxelApart) {
  LocalMapParams params;
  params.voxel_size = 0.5;
  params.min_point_spacing = 0.1;
  params.max_points_per_voxel = 200;
  LocalMap map(params);
  std::mt19937 rng(11);
  const auto dense = randomPoints(20000, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 2, 1), rng);
  const LocalMapInsertStats stats = map.insert(dense, Eigen::Vector3d::Zero(), 0);
  EXPECT_EQ(stats.added + stats.rejected_spacing, dense.size());
  EXPECT_GT(stats.rejected_spacing, 10000u);
  EXPECT_EQ(stats.rejected_full, 0u);

  const std::vector<Eigen::Vector3d> stored = map.points();
  ASSERT_EQ(stored.size(), map.size());
  std::size_t same_voxel_pairs = 0;
  for (std::size_t i = 0; i < stored.size(); ++i) {
    const Eigen::Vector3d vi = (stored[i] / params.voxel_size).array().floor();
    for (std::size_t j = i + 1; j < stored.size(); ++j) {
      if (((stored[j] / params.voxel_size).array().floor() != vi.array()).any()) continue;
      ++same_voxel_pairs;
      ASSERT_GE((stored[i] - stored[j]).norm(), params.min_point_spacing - 1e-6);
    }
  }
  EXPECT_GT(same_voxel_pairs, 1000u);

  // Seen again, the same surface adds nothing: every point is within spacing of a stored one.
  const LocalMapInsertStats again = map.insert(stored, Eigen::Vector3d::Zero(), 1);
  EXPECT_EQ(again.added, 0u);
  EXPECT_EQ(again.rejected_spacing, stored.size());
}

TEST(LocalMap, SpacingThresholdAndFullVoxel) {
  LocalMapParams params;
  params.min_point_spacing = 0.1;
  params.max_points_per_voxel = 3;
  LocalMap map(params);
  const Eigen::Vector3d a(0.2, 0.2, 0.2);
  EXPECT_EQ(map.insert({a, a + Eigen::Vector3d(0.09, 0, 0)}, Eigen::Vector3d::Zero(), 0).added, 1u);
  EXPECT_EQ(map.insert({a + Eigen::Vector3d(0.11, 0, 0)}, Eigen::Vector3d::Zero(), 0).added, 1u);
  const LocalMapInsertStats stats =
      map.insert({a + Eigen::Vector3d(0, 0.15, 0), a + Eigen::Vector3d(0, 0, 0.15),
                  a - Eigen::Vector3d(0.15, 0, 0)},
                 Eigen::Vector3d::Zero(), 0);
  EXPECT_EQ(stats.added, 1u);
  EXPECT_EQ(stats.rejected_full, 2u);
  EXPECT_EQ(map.size(), 3u);
  EXPECT_EQ(map.voxelCount(), 1u);
}

TEST(LocalMap, CapacityEvictsLeastRecentlySeenVoxels) {
  LocalMapParams params;
  params.voxel_size = 1.0;
  params.max_voxels = 40;
  params.max_range = 1e4;
  LocalMap map(params);
  // One point per voxel along x; voxel 0 is seen again at every frame, so it must survive.
  const Eigen::Vector3d keep(0.5, 0.5, 0.5);
  std::vector<Eigen::Vector3d> neighbours;
  for (std::uint64_t frame = 0; frame < 20; ++frame) {
    std::vector<Eigen::Vector3d> sweep{keep};
    for (std::uint64_t i = 0; i < 10; ++i)
      sweep.emplace_back(1.5 + static_cast<double>(frame * 10 + i), 0.5, 0.5);
    const LocalMapInsertStats stats = map.insert(sweep, Eigen::Vector3d::Zero(), frame);
    EXPECT_LE(map.voxelCount(), params.max_voxels);
    EXPECT_EQ(map.size(), map.voxelCount());
    if (frame >= 4) {
      EXPECT_EQ(stats.evicted_voxels, 10u) << "frame " << frame;
    }
    // The newest sweep is all there.
    for (const Eigen::Vector3d& p : sweep) ASSERT_EQ(map.nearest(p, 1, 0.01, neighbours), 1u);
  }
  EXPECT_EQ(map.voxelCount(), params.max_voxels);
  // Kept: voxel 0 and the 39 newest others, i.e. frames 17-19 and all of frame 16 but its first.
  EXPECT_EQ(map.nearest(keep, 1, 0.01, neighbours), 1u);
  EXPECT_EQ(map.nearest(Eigen::Vector3d(1.5 + 161, 0.5, 0.5), 1, 0.01, neighbours), 1u);
  EXPECT_EQ(map.nearest(Eigen::Vector3d(1.5 + 160, 0.5, 0.5), 1, 0.01, neighbours), 0u);
  EXPECT_EQ(map.nearest(Eigen::Vector3d(1.5, 0.5, 0.5), 1, 0.01, neighbours), 0u);
}

TEST(LocalMap, RangeRuleDropsFarVoxelsAndFarPoints) {
  LocalMapParams params;
  params.max_range = 30.0;
  params.range_check_travel = 1.0;
  LocalMap map(params);
  std::mt19937 rng(3);
  const auto near_start =
      randomPoints(2000, Eigen::Vector3d(-10, -10, 0), Eigen::Vector3d(10, 10, 2), rng);
  map.insert(near_start, Eigen::Vector3d::Zero(), 0);
  const std::size_t start_size = map.size();
  ASSERT_GT(start_size, 1000u);

  const LocalMapInsertStats far = map.insert({Eigen::Vector3d(31, 0, 0), Eigen::Vector3d(0, 29, 0)},
                                             Eigen::Vector3d::Zero(), 1);
  EXPECT_EQ(far.rejected_range, 1u);
  EXPECT_EQ(far.added, 1u);

  // 25 m on: voxels beyond 30 m of the vehicle go, the ones within stay.
  const Eigen::Vector3d vehicle(25, 0, 0);
  const LocalMapInsertStats moved = map.insert({}, vehicle, 2);
  EXPECT_GT(moved.evicted_voxels, 0u);
  for (const Eigen::Vector3d& p : map.points()) {
    EXPECT_LE((p - vehicle).norm(), params.max_range + params.voxel_size);
  }
  std::vector<Eigen::Vector3d> neighbours;
  EXPECT_EQ(map.nearest(Eigen::Vector3d(0, 29, 0), 1, 0.01, neighbours), 0u);
  EXPECT_GT(map.size(), 0u);
  EXPECT_LT(map.size(), start_size);

  // 100 m away nothing of it is left.
  map.insert({}, Eigen::Vector3d(100, 0, 0), 3);
  EXPECT_EQ(map.size(), 0u);
  EXPECT_EQ(map.voxelCount(), 0u);
}

TEST(LocalMap, AgeRuleDropsVoxelsNotSeenForTooLong) {
  LocalMapParams params;
  params.max_age_frames = 3;
  LocalMap map(params);
  const Eigen::Vector3d old_point(5.2, 0.2, 0.2);
  const Eigen::Vector3d seen_point(0.2, 0.2, 0.2);
  map.insert({old_point, seen_point}, Eigen::Vector3d::Zero(), 10);
  std::vector<Eigen::Vector3d> neighbours;
  for (std::uint64_t frame = 11; frame <= 15; ++frame) {
    map.insert({seen_point}, Eigen::Vector3d::Zero(), frame);
    const std::size_t expected = frame - 10 <= params.max_age_frames ? 1 : 0;
    EXPECT_EQ(map.nearest(old_point, 1, 0.01, neighbours), expected) << "frame " << frame;
    EXPECT_EQ(map.nearest(seen_point, 1, 0.01, neighbours), 1u);
  }
  EXPECT_EQ(map.voxelCount(), 1u);
}

TEST(LocalMap, RejectsBadInputAndParams) {
  LocalMap map;
  map.insert({Eigen::Vector3d(1, 1, 1)}, Eigen::Vector3d::Zero(), 5);
  EXPECT_THROW(map.insert({}, Eigen::Vector3d::Zero(), 4), std::invalid_argument);
  const double nan = std::nan("");
  const LocalMapInsertStats stats =
      map.insert({Eigen::Vector3d(nan, 0, 0)}, Eigen::Vector3d::Zero(), 5);
  EXPECT_EQ(stats.rejected_range, 1u);
  EXPECT_EQ(map.size(), 1u);

  LocalMapParams bad;
  bad.voxel_size = 0.0;
  try {
    LocalMap rejected(bad);
    FAIL() << "voxel_size 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("voxel_size"), std::string::npos);
  }
  bad = LocalMapParams{};
  bad.max_points_per_voxel = 0;
  EXPECT_THROW(LocalMap{bad}, std::invalid_argument);
}

TEST(LocalMap, MemoryIsReportedAndClearReleasesIt) {
  LocalMap map;
  std::mt19937 rng(5);
  const std::size_t empty_bytes = map.memoryBytes();
  map.insert(randomPoints(5000, Eigen::Vector3d(-20, -20, 0), Eigen::Vector3d(20, 20, 3), rng),
             Eigen::Vector3d::Zero(), 0);
  const std::size_t full_bytes = map.memoryBytes();
  // At least the stored coordinates and one hash entry per voxel.
  EXPECT_GE(full_bytes, empty_bytes + map.size() * 3 * sizeof(float) + map.voxelCount() * 12);
  map.clear();
  EXPECT_EQ(map.size(), 0u);
  EXPECT_EQ(map.voxelCount(), 0u);
  EXPECT_EQ(map.memoryBytes(), empty_bytes);
  map.insert({Eigen::Vector3d(1, 1, 1)}, Eigen::Vector3d::Zero(), 0);  // frames restart after clear
  EXPECT_EQ(map.size(), 1u);
}

TEST(VoxelIndex, MatchesAStandardMapAcrossBlockBordersAndNegativeCoordinates) {
  VoxelIndex index;
  std::unordered_map<std::uint64_t, std::int32_t> reference;
  std::mt19937 rng(17);
  std::uniform_int_distribution<std::int32_t> coord(-9, 9);
  std::size_t freed_blocks = 0;
  for (std::int32_t step = 0; step < 40000; ++step) {
    const VoxelKey c{coord(rng), coord(rng), coord(rng)};
    const std::uint64_t key = packVoxelKey(c);
    if (reference.count(key) != 0) {
      EXPECT_TRUE(index.erase(c));
      EXPECT_FALSE(index.erase(c));
      reference.erase(key);
      freed_blocks += index.block(VoxelIndex::blockKey(c)) == nullptr ? 1 : 0;
    } else {
      EXPECT_EQ(index.find(c), VoxelIndex::kNotFound);
      index.insert(c, step);
      reference.emplace(key, step);
    }
    ASSERT_EQ(index.size(), reference.size());
    ASSERT_EQ(index.find(c), reference.count(key) != 0 ? reference[key] : VoxelIndex::kNotFound);
  }
  for (std::int32_t x = -10; x <= 10; ++x) {
    for (std::int32_t y = -10; y <= 10; ++y) {
      for (std::int32_t z = -10; z <= 10; ++z) {
        const auto it = reference.find(packVoxelKey(VoxelKey{x, y, z}));
        ASSERT_EQ(index.find(VoxelKey{x, y, z}),
                  it == reference.end() ? VoxelIndex::kNotFound : it->second);
      }
    }
  }
  EXPECT_GT(freed_blocks, 0u);          // emptied blocks leave the table
  EXPECT_LE(index.blockCount(), 216u);  // blocks -3 to 2 per axis hold [-9, 9]
  EXPECT_NE(packVoxelKey(VoxelKey{-1, 0, 0}), packVoxelKey(VoxelKey{0, 0, -1}));
  // -1 and 0 are in different blocks; -4 and -1 in the same one.
  EXPECT_NE(VoxelIndex::blockKey(VoxelKey{-1, 0, 0}), VoxelIndex::blockKey(VoxelKey{0, 0, 0}));
  EXPECT_EQ(VoxelIndex::blockKey(VoxelKey{-4, 0, 0}), VoxelIndex::blockKey(VoxelKey{-1, 0, 0}));
  EXPECT_NE(VoxelIndex::cellOf(VoxelKey{-4, 0, 0}), VoxelIndex::cellOf(VoxelKey{-1, 0, 0}));
}

TEST(VoxelIndex, BlocksComeAndGoWithoutLosingOthers) {
  // One voxel per block (coordinates 4 apart): every erase removes a block from the table, so the
  // backward-shift deletion of colliding blocks is exercised on every step.
  VoxelIndex index;
  std::unordered_map<std::uint64_t, std::int32_t> reference;
  std::mt19937 rng(19);
  std::uniform_int_distribution<std::int32_t> coord(-12, 12);
  for (std::int32_t step = 0; step < 30000; ++step) {
    const VoxelKey c{4 * coord(rng), 4 * coord(rng), 4 * (coord(rng) / 3) + 1};
    const std::uint64_t key = packVoxelKey(c);
    if (reference.count(key) != 0) {
      ASSERT_TRUE(index.erase(c));
      reference.erase(key);
    } else {
      index.insert(c, step);
      reference.emplace(key, step);
    }
    ASSERT_EQ(index.blockCount(), reference.size());
    if (step % 500 == 0) {
      for (const auto& [k, slot] : reference) {
        const VoxelKey back{static_cast<std::int32_t>(k >> 42) - kVoxelCoordLimit,
                            static_cast<std::int32_t>((k >> 21) & 0x1fffff) - kVoxelCoordLimit,
                            static_cast<std::int32_t>(k & 0x1fffff) - kVoxelCoordLimit};
        ASSERT_EQ(index.find(back), slot) << "step " << step;
      }
    }
  }
  EXPECT_GT(reference.size(), 1000u);
}

}  // namespace
}  // namespace duloc::core
