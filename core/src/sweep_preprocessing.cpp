// Range/NaN filtering and voxel thinning of a sweep.
#include "duloc/core/sweep_preprocessing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "duloc/core/local_map_hash.hpp"

namespace duloc::core {
namespace {

/// floor() of a value within int range, in two instructions.
inline int floorToInt(float v) {
  const int i = static_cast<int>(v);
  return i - (v < static_cast<float>(i) ? 1 : 0);
}

constexpr float kMaxPointTime =
    0.2F;  // [s] a 10 Hz sweep spans 0.1 s; beyond twice that is corrupt

/// The voxels of one sweep: key -> the point nearest the voxel's centre so far, kept inline in an
/// open-addressing table (linear probing, at most half full), with the voxels' first-seen order
/// beside it. A sweep of ~30 k raw points fills a few thousand voxels: the table stays in the
/// cache and a probe is one cache line, where a node-based map chases pointers per point.
class SweepVoxels {
 public:
  explicit SweepVoxels(std::size_t expected_voxels) {
    std::size_t capacity = 1024;
    while (capacity < 2 * expected_voxels) capacity *= 2;
    table_.assign(capacity, Slot{});
    mask_ = capacity - 1;
    order_.reserve(expected_voxels);
  }

  /// Keeps point `index` for voxel `key` if it is the first or nearer the centre than the kept one.
  /// A laser's successive returns mostly fall in one voxel, but a fused sweep interleaves the
  /// lasers of both heads: the last voxel of each ring is remembered and compared first, without
  /// hashing (a sweep without rings has one).
  void offer(std::uint64_t key, std::uint16_t ring, std::uint32_t index, float distance2) {
    Recent& recent = recent_[ring % kRecentRings];
    if (key != recent.key) {
      recent.key = key;
      recent.bucket = find(key);
    }
    Slot& slot = table_[recent.bucket];
    if (slot.key == key) {
      // Which return is nearer the centre is a coin toss: a mask and a min, not a branch to
      // mispredict (the compiler turned plain selects back into one).
      const std::uint32_t nearer = 0U - static_cast<std::uint32_t>(distance2 < slot.distance2);
      slot.index = (index & nearer) | (slot.index & ~nearer);
      slot.distance2 = std::min(distance2, slot.distance2);
      return;
    }
    slot = Slot{key, index, distance2};
    order_.push_back(static_cast<std::uint32_t>(recent.bucket));
    if (2 * order_.size() > table_.size()) {
      grow();
      for (Recent& r : recent_) r.key = kEmptyKey;  // the buckets moved
    }
  }

  /// The kept point indices, in the order their voxels were first seen.
  std::vector<std::uint32_t> kept() const {
    std::vector<std::uint32_t> indices;
    indices.reserve(order_.size());
    for (const std::uint32_t bucket : order_) indices.push_back(table_[bucket].index);
    return indices;
  }

 private:
  struct Slot {
    std::uint64_t key = kEmptyKey;
    std::uint32_t index = 0;
    float distance2 = 0.0F;
  };
  /// The bucket holding `key`, or the empty one where it goes.
  std::size_t find(std::uint64_t key) const {
    std::size_t bucket = bucketOf(key);
    while (table_[bucket].key != key && table_[bucket].key != kEmptyKey)
      bucket = (bucket + 1) & mask_;
    return bucket;
  }
  std::size_t bucketOf(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> 40) & mask_;
  }
  void grow() {
    std::vector<Slot> old;
    old.swap(table_);
    table_.assign(2 * old.size(), Slot{});
    mask_ = table_.size() - 1;
    for (std::uint32_t& bucket : order_) {
      const Slot& slot = old[bucket];
      std::size_t to = bucketOf(slot.key);
      while (table_[to].key != kEmptyKey) to = (to + 1) & mask_;
      table_[to] = slot;
      bucket = static_cast<std::uint32_t>(to);
    }
  }

  std::vector<Slot> table_;
  std::vector<std::uint32_t> order_;  ///< buckets of the voxels, first seen first
  std::size_t mask_ = 0;
  /// The voxel a ring's previous return fell in, and its bucket.
  struct Recent {
    std::uint64_t key = kEmptyKey;
    std::size_t bucket = 0;
  };
  static constexpr std::size_t kRecentRings = 64;
  std::array<Recent, kRecentRings> recent_{};
};

/// Counts why `point` is not used: not finite, then a time outside [0, kMaxPointTime], then range.
void countDropped(const LidarPoint& point, float range2, float min2, float max2,
                  PreprocessedSweep& out) {
  if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z) ||
      !std::isfinite(point.time)) {
    ++out.non_finite;
  } else if (point.time < 0.0F || point.time > kMaxPointTime) {
    ++out.bad_time;
  } else if (range2 < min2 || range2 > max2) {
    ++out.out_of_range;
  }
}

}  // namespace

PreprocessedSweep preprocessSweep(const LidarSweep& sweep, const PreprocessParams& params) {
  PreprocessedSweep out;
  out.input_points = sweep.points.size();
  out.voxel_size = params.voxel_size;
  SweepVoxels voxels(sweep.points.size() / 8 + 16);
  const auto inverse = static_cast<float>(1.0 / params.voxel_size);
  const auto min2 = static_cast<float>(params.min_range * params.min_range);
  const auto max2 = static_cast<float>(params.max_range * params.max_range);
  float end_time = 0.0F;
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    const LidarPoint& point = sweep.points[i];
    const float range2 = point.x * point.x + point.y * point.y + point.z * point.z;
    // One test for the usual point (every comparison with a NaN is false); the reason after.
    if (!(range2 >= min2 && range2 <= max2 && point.time >= 0.0F && point.time <= kMaxPointTime)) {
      countDropped(point, range2, min2, max2, out);
      continue;
    }
    end_time = std::max(end_time, point.time);
    // The sweep's own thinning voxels, which no map's grid has to match: a float product and
    // floorToInt are the cheapest floor (core::voxelKeyOf would keep other points at boundaries).
    const float sx = point.x * inverse, sy = point.y * inverse, sz = point.z * inverse;
    const VoxelKey key{floorToInt(sx), floorToInt(sy), floorToInt(sz)};
    const float dx = sx - static_cast<float>(key.x) - 0.5F;
    const float dy = sy - static_cast<float>(key.y) - 0.5F;
    const float dz = sz - static_cast<float>(key.z) - 0.5F;
    voxels.offer(packVoxelKey(key), point.ring, static_cast<std::uint32_t>(i),
                 dx * dx + dy * dy + dz * dz);
  }
  out.end_time = static_cast<double>(end_time);
  const std::vector<std::uint32_t> kept = voxels.kept();
  out.points.reserve(kept.size());
  for (const std::uint32_t index : kept) {
    const LidarPoint& point = sweep.points[index];
    out.points.push_back(
        {Eigen::Vector3d(point.x, point.y, point.z), static_cast<double>(point.time), point.ring});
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
