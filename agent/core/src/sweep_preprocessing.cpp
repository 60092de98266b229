// Range/NaN filtering and voxel thinning of a sweep.
#include "duloc/core/sweep_preprocessing.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace duloc::core {
namespace {

struct VoxelHash {
  std::size_t operator()(const Eigen::Vector3i& k) const {
    return static_cast<std::size_t>((static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.x())) * 73856093ULL) ^
                                    (static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.y())) * 19349669ULL) ^
                                    (static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.z())) * 83492791ULL));
  }
};

/// floor() of a value within int range, in two instructions.
inline int floorToInt(double v) {
  const int i = static_cast<int>(v);
  return i - (v < static_cast<double>(i) ? 1 : 0);
}

constexpr double kMaxPointTime = 0.2;  // [s] a 10 Hz sweep spans 0.1 s; beyond twice that is corrupt

}  // namespace

PreprocessedSweep preprocessSweep(const LidarSweep& sweep, const PreprocessParams& params) {
  PreprocessedSweep out;
  out.input_points = sweep.points.size();
  out.voxel_size = params.voxel_size;
  struct Best {
    std::size_t index;
    double distance2;
  };
  std::unordered_map<Eigen::Vector3i, Best, VoxelHash> voxels;
  voxels.reserve(sweep.points.size() / 4 + 16);
  const double inverse = 1.0 / params.voxel_size;
  const double min2 = params.min_range * params.min_range;
  const double max2 = params.max_range * params.max_range;
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    const LidarPoint& point = sweep.points[i];
    if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z) || !std::isfinite(point.time)) {
      ++out.non_finite;
      continue;
    }
    if (point.time < 0.0F || point.time > kMaxPointTime) {
      ++out.bad_time;
      continue;
    }
    const Eigen::Vector3d p(point.x, point.y, point.z);
    const double range2 = p.squaredNorm();
    if (range2 < min2 || range2 > max2) {
      ++out.out_of_range;
      continue;
    }
    out.end_time = std::max(out.end_time, static_cast<double>(point.time));
    const Eigen::Vector3d scaled = p * inverse;
    const Eigen::Vector3i key(floorToInt(scaled.x()), floorToInt(scaled.y()), floorToInt(scaled.z()));
    const double distance2 = (scaled - key.cast<double>() - Eigen::Vector3d::Constant(0.5)).squaredNorm();
    const auto [it, inserted] = voxels.try_emplace(key, Best{i, distance2});
    if (!inserted && distance2 < it->second.distance2) it->second = Best{i, distance2};
  }
  out.points.reserve(voxels.size());
  for (const auto& [key, best] : voxels) {
    const LidarPoint& point = sweep.points[best.index];
    out.points.push_back({Eigen::Vector3d(point.x, point.y, point.z), static_cast<double>(point.time)});
  }
  return out;
}

double nextVoxelSize(double used, std::size_t points, const PreprocessParams& params) {
  if (params.max_points == 0 || points == 0) return params.voxel_size;
  const double target = 0.9 * static_cast<double>(params.max_points);
  const double wanted = used * std::sqrt(static_cast<double>(points) / target);
  const double next = 0.5 * (used + wanted);
  return std::clamp(next, params.voxel_size, std::max(params.voxel_size, params.max_voxel_size));
}

}  // namespace duloc::core
