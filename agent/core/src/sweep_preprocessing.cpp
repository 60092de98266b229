// Range/NaN filtering and voxel thinning of a sweep.
#include "duloc/core/sweep_preprocessing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "duloc/core/local_map_hash.hpp"

namespace duloc::core {
namespace {

/// floor() of a value within int range, in two instructions.
inline int floorToInt(double v) {
  const int i = static_cast<int>(v);
  return i - (v < static_cast<double>(i) ? 1 : 0);
}

constexpr double kMaxPointTime = 0.2;  // [s] a 10 Hz sweep spans 0.1 s; beyond twice that is corrupt

/// The voxels of one sweep: key -> the point nearest the voxel's centre so far, in an
/// open-addressing table (linear probing, at most half full) whose entries stay in first-seen
/// order. A sweep of ~30 k raw points fills only a few thousand voxels, so the table stays in
/// the cache, where a node-based map chases a pointer per point.
class SweepVoxels {
 public:
  explicit SweepVoxels(std::size_t expected) {
    std::size_t capacity = 64;
    while (capacity < 2 * expected) capacity *= 2;
    table_.assign(capacity, kFree);
    mask_ = capacity - 1;
    best_.reserve(expected);
  }

  /// Keeps point `index` for voxel `key` if it is the first or nearer the centre than the kept one.
  void offer(std::uint64_t key, std::size_t index, double distance2) {
    std::size_t bucket = bucketOf(key);
    while (table_[bucket] != kFree) {
      Best& kept = best_[table_[bucket]];
      if (kept.key == key) {
        if (distance2 < kept.distance2) kept = Best{key, index, distance2};
        return;
      }
      bucket = (bucket + 1) & mask_;
    }
    table_[bucket] = static_cast<std::uint32_t>(best_.size());
    best_.push_back(Best{key, index, distance2});
    if (2 * best_.size() > table_.size()) grow();
  }

  struct Best {
    std::uint64_t key;
    std::size_t index;
    double distance2;
  };
  const std::vector<Best>& kept() const { return best_; }

 private:
  static constexpr std::uint32_t kFree = ~std::uint32_t{0};
  std::size_t bucketOf(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> 32) & mask_;
  }
  void grow() {
    table_.assign(2 * table_.size(), kFree);
    mask_ = table_.size() - 1;
    for (std::size_t i = 0; i < best_.size(); ++i) {
      std::size_t bucket = bucketOf(best_[i].key);
      while (table_[bucket] != kFree) bucket = (bucket + 1) & mask_;
      table_[bucket] = static_cast<std::uint32_t>(i);
    }
  }

  std::vector<std::uint32_t> table_;  ///< index into best_, or kFree
  std::vector<Best> best_;
  std::size_t mask_ = 0;
};

}  // namespace

PreprocessedSweep preprocessSweep(const LidarSweep& sweep, const PreprocessParams& params) {
  PreprocessedSweep out;
  out.input_points = sweep.points.size();
  out.voxel_size = params.voxel_size;
  SweepVoxels voxels(sweep.points.size() / 8 + 16);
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
    const VoxelCoord key{floorToInt(scaled.x()), floorToInt(scaled.y()), floorToInt(scaled.z())};
    const Eigen::Vector3d centre(key.x + 0.5, key.y + 0.5, key.z + 0.5);
    voxels.offer(packVoxelKey(key), i, (scaled - centre).squaredNorm());
  }
  out.points.reserve(voxels.kept().size());
  for (const auto& best : voxels.kept()) {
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
