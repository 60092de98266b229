// Properties of the one voxel rule (core/voxel_key.hpp): floor for negative coordinates, exact
// boundaries, clamping of absurd values without undefined behaviour, block division, the hash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <tuple>
#include <unordered_set>

#include "duloc/core/voxel_key.hpp"

namespace duloc::core {
namespace {

constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();
constexpr std::int32_t kMax = std::numeric_limits<std::int32_t>::max();

TEST(VoxelKey, NegativeCoordinatesRoundDown) {
  EXPECT_EQ(cellIndex(-0.5, 1.0), -1);
  EXPECT_EQ(cellIndex(-1e-300, 1.0), -1);
  EXPECT_EQ(cellIndex(-0.0, 1.0), 0);
  EXPECT_EQ(cellIndex(-2.51, 0.5), -6);
  EXPECT_EQ(voxelKeyOf(Eigen::Vector3d(-0.5, 0.5, -1.0), 1.0), (VoxelKey{-1, 0, -1}));
}

class VoxelBoundary : public ::testing::TestWithParam<double> {};

TEST_P(VoxelBoundary, ACoordinateOnABoundaryOpensTheCellAbove) {
  const double edge = GetParam();  // powers of two: k * edge is exact
  for (std::int32_t k = -1000; k <= 1000; ++k) {
    const double b = k * edge;
    // Below 0 the next double is subnormal, and divided by an edge above 1 it rounds to -0.
    const double below =
        k == 0 ? -std::numeric_limits<double>::min() : std::nextafter(b, -HUGE_VAL);
    EXPECT_EQ(cellIndex(b, edge), k) << b;
    EXPECT_EQ(cellIndex(below, edge), k - 1) << b;
    EXPECT_EQ(cellIndex(std::nextafter(b, HUGE_VAL), edge), k) << b;
    const auto f = static_cast<float>(b);
    EXPECT_EQ(cellIndex(std::nextafter(f, -HUGE_VALF), edge), k - 1) << b;
    EXPECT_EQ(cellIndex(std::nextafter(f, HUGE_VALF), edge), k) << b;
  }
}

INSTANTIATE_TEST_SUITE_P(PowersOfTwo, VoxelBoundary, ::testing::Values(0.125, 0.5, 1.0, 4.0));

TEST(VoxelKey, APointInsideACellGetsThatCellForAnyEdge) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::int32_t> cell(-2000000, 2000000);
  std::uniform_real_distribution<double> inside(0.01, 0.99);
  for (const double edge : {0.1, 0.15, 0.2, 0.3, 1.3}) {
    for (int i = 0; i < 20000; ++i) {
      const std::int32_t k = cell(rng);
      EXPECT_EQ(cellIndex((k + inside(rng)) * edge, edge), k) << k << " " << edge;
    }
  }
}

TEST(VoxelKey, CellsNeverDecreaseAlongAnAxis) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coordinate(-1e4, 1e4);
  for (const double edge : {0.15, 0.3, 1.0}) {
    for (int i = 0; i < 20000; ++i) {
      double a = coordinate(rng);
      double b = i % 2 == 0 ? std::nextafter(a, HUGE_VAL) : coordinate(rng);
      if (b < a) std::swap(a, b);
      EXPECT_LE(cellIndex(a, edge), cellIndex(b, edge)) << a << " " << b << " " << edge;
    }
  }
}

TEST(VoxelKey, AFloatPointAndItsDoubleCopyShareTheirVoxel) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> coordinate(-5000.0F, 5000.0F);
  for (int i = 0; i < 10000; ++i) {
    const Eigen::Vector3f p(coordinate(rng), coordinate(rng), coordinate(rng));
    EXPECT_EQ(voxelKeyOf(p, 0.3), voxelKeyOf(p.cast<double>(), 0.3));
  }
}

TEST(VoxelKey, HugeAndNonFiniteValuesClampToTheIntRange) {
  EXPECT_EQ(cellIndex(1e300, 1.0), kMax);
  EXPECT_EQ(cellIndex(-1e300, 1.0), kMin);
  EXPECT_EQ(cellIndex(HUGE_VAL, 0.5), kMax);
  EXPECT_EQ(cellIndex(-HUGE_VAL, 0.5), kMin);
  EXPECT_EQ(cellIndex(std::numeric_limits<double>::quiet_NaN(), 1.0), kMin);
  EXPECT_EQ(cellIndex(std::numeric_limits<float>::max(), 1e-3), kMax);
  EXPECT_EQ(cellIndex(2147483647.5, 1.0), kMax);
  EXPECT_EQ(cellIndex(2147483648.0, 1.0), kMax);
  EXPECT_EQ(cellIndex(2147483646.5, 1.0), kMax - 1);
  EXPECT_EQ(cellIndex(-2147483648.0, 1.0), kMin);
  EXPECT_EQ(cellIndex(-2147483647.5, 1.0), kMin);
  EXPECT_EQ(cellIndex(-2147483647.0, 1.0), kMin + 1);
}

TEST(VoxelKey, FloorDivisionFindsTheBlockOfAnyCell) {
  for (std::int32_t d = 1; d <= 9; ++d) {
    for (std::int32_t v = -200; v <= 200; ++v) {
      EXPECT_EQ(floorDiv(v, d), static_cast<std::int32_t>(std::floor(static_cast<double>(v) / d)))
          << v << "/" << d;
    }
    for (const std::int32_t v : {kMin, kMin + 1, kMax - 1, kMax}) {
      const std::int64_t q = floorDiv(v, d);
      EXPECT_LE(q * d, v) << v << "/" << d;
      EXPECT_GT((q + 1) * d, v) << v << "/" << d;
    }
  }
  EXPECT_EQ(floorDiv(kMin, 8), -268435456);
  EXPECT_EQ(floorDiv(kMax, 8), 268435455);
}

TEST(VoxelKey, KeysOrderByXThenYThenZ) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::int32_t> c(-2, 2);
  for (int i = 0; i < 2000; ++i) {
    const VoxelKey a{c(rng), c(rng), c(rng)};
    const VoxelKey b{c(rng), c(rng), c(rng)};
    EXPECT_EQ(a < b, std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z));
    EXPECT_EQ(a == b, !(a < b) && !(b < a));
    EXPECT_EQ(a != b, !(a == b));
  }
}

TEST(VoxelKey, NeighbouringVoxelsHashApart) {
  const VoxelKeyHash hash;
  std::unordered_set<std::size_t> hashes;
  for (std::int32_t x = -8; x < 8; ++x) {
    for (std::int32_t y = -8; y < 8; ++y) {
      for (std::int32_t z = -8; z < 8; ++z) hashes.insert(hash(VoxelKey{x, y, z}));
    }
  }
  EXPECT_EQ(hashes.size(), 4096u);
  EXPECT_EQ(hash(VoxelKey{-3, 4, 5}), hash(VoxelKey{-3, 4, 5}));
}

}  // namespace
}  // namespace duloc::core
