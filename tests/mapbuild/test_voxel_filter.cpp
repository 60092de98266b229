// Chunked voxel filter: one centroid per voxel with the mean intensity, and the same result
// whatever the chunk size, including across negative coordinates.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <tuple>

#include "duloc/mapbuild/voxel_filter.hpp"

namespace duloc::mapbuild {
namespace {

PointMap randomCloud(std::size_t n, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> xy(-30.0F, 30.0F);
  std::uniform_real_distribution<float> z(0.0F, 3.0F);
  std::uniform_real_distribution<float> intensity(0.0F, 255.0F);
  PointMap cloud;
  for (std::size_t i = 0; i < n; ++i)
    cloud.push_back({xy(random), xy(random), z(random)}, intensity(random));
  return cloud;
}

using Key = std::tuple<long, long, long>;

std::map<Key, Eigen::Vector4f> byVoxel(const PointMap& map, float leaf) {
  std::map<Key, Eigen::Vector4f> out;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const Eigen::Vector3f& p = map.points[i];
    out[{std::lround(std::floor(p.x() / leaf)), std::lround(std::floor(p.y() / leaf)),
         std::lround(std::floor(p.z() / leaf))}] =
        Eigen::Vector4f(p.x(), p.y(), p.z(), map.intensity[i]);
  }
  return out;
}

TEST(VoxelFilter, KeepsOneCentroidWithTheMeanIntensityPerVoxel) {
  PointMap cloud;
  cloud.push_back({0.05F, 0.05F, 0.05F}, 10.0F);
  cloud.push_back({0.15F, 0.15F, 0.15F}, 30.0F);
  cloud.push_back({0.55F, 0.05F, 0.05F}, 50.0F);
  cloud.push_back({-0.05F, -0.05F, 0.05F}, 70.0F);
  VoxelFilterParams params;
  params.leaf_size_m = 0.2;
  const PointMap out = voxelFilter(std::move(cloud), params);
  ASSERT_EQ(out.size(), 3u);
  const auto voxels = byVoxel(out, 0.2F);
  const Eigen::Vector4f first = voxels.at({0, 0, 0});
  EXPECT_NEAR(first.x(), 0.10F, 1e-5F);
  EXPECT_NEAR(first.w(), 20.0F, 1e-4F);
  EXPECT_NEAR(voxels.at({-1, -1, 0}).w(), 70.0F, 1e-4F);
}

TEST(VoxelFilter, ChunkSizeDoesNotChangeTheResult) {
  VoxelFilterParams whole;
  whole.leaf_size_m = 0.5;
  whole.chunk_size_m = 1000.0;
  VoxelFilterParams chunked = whole;
  chunked.chunk_size_m = 1.5;
  const auto reference = byVoxel(voxelFilter(randomCloud(200000, 1), whole), 0.5F);
  const auto split = byVoxel(voxelFilter(randomCloud(200000, 1), chunked), 0.5F);
  ASSERT_EQ(reference.size(), split.size());
  for (const auto& [key, value] : reference) {
    ASSERT_TRUE(split.count(key));
    EXPECT_LT((split.at(key) - value).norm(), 1e-3F);
  }
}

TEST(VoxelFilter, DropsSparseVoxelsAndRejectsBadLeaves) {
  PointMap cloud;
  cloud.push_back({0.05F, 0.05F, 0.05F}, 1.0F);
  cloud.push_back({0.06F, 0.05F, 0.05F}, 1.0F);
  cloud.push_back({5.0F, 5.0F, 0.05F}, 1.0F);
  VoxelFilterParams params;
  params.min_points_per_voxel = 2;
  EXPECT_EQ(voxelFilter(std::move(cloud), params).size(), 1u);
  params = {};
  params.leaf_size_m = 0.001;
  EXPECT_THROW(params.validate(), std::invalid_argument);
  params = {};
  params.chunk_size_m = 1000.0;  // 5000 leaves of 0.2 m: beyond PCL's index range in 3D
  EXPECT_THROW(params.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::mapbuild
