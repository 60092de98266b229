// Chunked pcl::VoxelGrid. PCL stays in this file: its headers are heavy and the public header
// only speaks PointMap.
#include "duloc/mapbuild/voxel_filter.hpp"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

#include "duloc/core/voxel_key.hpp"

namespace duloc::mapbuild {
namespace {

struct ChunkKey {
  std::int32_t x = 0;
  std::int32_t y = 0;
  bool operator<(const ChunkKey& other) const { return x != other.x ? x < other.x : y < other.y; }
  bool operator==(const ChunkKey& other) const { return x == other.x && y == other.y; }
};

/// Chunks are whole numbers of leaves, so a leaf never straddles two chunks. The leaves are
/// pcl::VoxelGrid's, so its index is computed here as PCL computes it (float product with the
/// inverse leaf), not by core::voxelKeyOf: the two can differ next to a leaf boundary.
ChunkKey chunkOf(const Eigen::Vector3f& p, float inverse_leaf, std::int32_t leaves_per_chunk) {
  const auto vx = static_cast<std::int32_t>(std::floor(p.x() * inverse_leaf));
  const auto vy = static_cast<std::int32_t>(std::floor(p.y() * inverse_leaf));
  return {core::floorDiv(vx, leaves_per_chunk), core::floorDiv(vy, leaves_per_chunk)};
}

}  // namespace

void VoxelFilterParams::validate() const {
  if (!std::isfinite(leaf_size_m) || leaf_size_m < 0.01 || leaf_size_m > 10.0) {
    throw std::invalid_argument("VoxelFilterParams.leaf_size_m must be in 0.01..10 m, got " +
                                std::to_string(leaf_size_m));
  }
  if (!std::isfinite(chunk_size_m) || chunk_size_m < leaf_size_m) {
    throw std::invalid_argument("VoxelFilterParams.chunk_size_m must be >= leaf_size_m, got " +
                                std::to_string(chunk_size_m));
  }
  // PCL's voxel index is a 32-bit product of the three extents; keep a chunk well inside it
  // for any height up to 1 km.
  if (chunk_size_m / leaf_size_m > 2000.0) {
    throw std::invalid_argument("VoxelFilterParams.chunk_size_m must be at most 2000 leaves, got " +
                                std::to_string(chunk_size_m / leaf_size_m));
  }
}

PointMap voxelFilter(PointMap&& input, const VoxelFilterParams& params) {
  params.validate();
  if (input.intensity.size() != input.points.size()) {
    throw std::invalid_argument("voxelFilter: intensity and points differ in size");
  }
  const float inverse_leaf = 1.0F / static_cast<float>(params.leaf_size_m);
  const auto leaves_per_chunk = std::max<std::int32_t>(
      1, static_cast<std::int32_t>(std::lround(params.chunk_size_m / params.leaf_size_m)));
  const std::size_t n = input.size();
  std::vector<ChunkKey> chunk(n);
  for (std::size_t i = 0; i < n; ++i)
    chunk[i] = chunkOf(input.points[i], inverse_leaf, leaves_per_chunk);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0U);
  std::stable_sort(order.begin(), order.end(),
                   [&chunk](std::uint32_t a, std::uint32_t b) { return chunk[a] < chunk[b]; });

  PointMap output;
  pcl::VoxelGrid<pcl::PointXYZI> grid;
  const auto leaf = static_cast<float>(params.leaf_size_m);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.setMinimumPointsNumberPerVoxel(params.min_points_per_voxel);
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZI>>();
  pcl::PointCloud<pcl::PointXYZI> filtered;
  std::size_t begin = 0;
  while (begin < n) {
    std::size_t end = begin;
    while (end < n && chunk[order[end]] == chunk[order[begin]]) ++end;
    cloud->clear();
    cloud->reserve(end - begin);
    for (std::size_t k = begin; k < end; ++k) {
      const Eigen::Vector3f& p = input.points[order[k]];
      pcl::PointXYZI point;
      point.x = p.x();
      point.y = p.y();
      point.z = p.z();
      point.intensity = input.intensity[order[k]];
      cloud->push_back(point);
    }
    grid.setInputCloud(cloud);
    grid.filter(filtered);
    for (const pcl::PointXYZI& point : filtered.points)
      output.push_back({point.x, point.y, point.z}, point.intensity);
    begin = end;
  }
  input = PointMap{};
  return output;
}

}  // namespace duloc::mapbuild
