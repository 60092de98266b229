// The estimator's live local map: the registered points of recent sweeps in an iVox-style voxel
// hash (faster-lio), with exact k-nearest-neighbour queries for the local-map planes of eq.
// (6)-(7). Each voxel holds a bounded number of points kept a minimum spacing apart, so the map
// stays evenly dense however often a surface is seen; voxels far from the vehicle, not seen for a
// while or beyond the capacity (least recently seen first) are dropped, so memory is bounded.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "duloc/common/huge_page_allocator.hpp"
#include "duloc/core/local_map_hash.hpp"

namespace duloc::core {

/// The search neighbourhood's half-width in voxels: max_search_radius <= this * voxel_size.
constexpr int kMaxSearchRings = 8;

/// Defaults chosen by measurement (tests/core/bench_local_map, a scanned street of ~2300-point
/// sweeps): 1 m voxels answer a 5-NN query from ~6 voxels and ~3 index blocks where 0.5 m ones need
/// ~8 and ~4, and 0.2 m spacing gives better normals than 0.1 m at half the memory.
struct LocalMapParams {
  double voxel_size = 1.0;                ///< edge of a hashed voxel [m]
  std::size_t max_points_per_voxel = 30;  ///< a full voxel takes no more points
  double min_point_spacing = 0.2;  ///< a point closer than this to one of its voxel is dropped [m]
  std::size_t max_voxels = 50000;  ///< capacity (~26 MB at the defaults); beyond it the least
                                   ///< recently seen voxels go
  double max_range = 100.0;  ///< voxels with the centre farther than this from the vehicle go [m]
  double range_check_travel =
      1.0;  ///< the range rule is applied again once the vehicle moved this far [m]
  std::uint64_t max_age_frames =
      0;                           ///< voxels not seen in more frames than this go; 0: no age limit
  double max_search_radius = 1.0;  ///< nearest() never reports a point farther than this [m];
                                   ///< at most kMaxSearchRings voxel sizes

  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

/// What one insert() did.
struct LocalMapInsertStats {
  std::size_t added = 0;             ///< points stored
  std::size_t rejected_spacing = 0;  ///< dropped: too close to a point of their voxel
  std::size_t rejected_full = 0;     ///< dropped: their voxel was full
  std::size_t rejected_range =
      0;  ///< dropped: farther than max_range, not finite, or off the key grid
  std::size_t evicted_voxels = 0;  ///< voxels removed by capacity, range or age
};

/// Not thread-safe for writes; const queries may run concurrently with each other.
class LocalMap {
 public:
  /// The largest k nearest() answers.
  static constexpr std::size_t kMaxNeighbours = 64;

  /// Validates params (throws std::invalid_argument).
  explicit LocalMap(const LocalMapParams& params = LocalMapParams{});

  /// Inserts a sweep's registered points (in `map`) seen from p_map_vehicle at sweep `frame`
  /// (a counter that never decreases, e.g. the sweep index; throws std::invalid_argument if it
  /// does). First removes the voxels too old or (after range_check_travel) out of range, then
  /// stores each point unless it is farther than max_range from the vehicle, its voxel is full, or
  /// it is closer than min_point_spacing to a point of its voxel. Every voxel a point falls in
  /// counts as seen at `frame`; a new voxel beyond max_voxels replaces the least recently seen.
  LocalMapInsertStats insert(const std::vector<Eigen::Vector3d>& points_map,
                             const Eigen::Vector3d& p_map_vehicle, std::uint64_t frame);

  /// The k points nearest to p_map within r = min(max_distance, max_search_radius), sorted by
  /// distance, into neighbours (and their squared distances [m^2] if asked). Exact: no point
  /// within r that is nearer than the last one reported is left out. Returns how many were found
  /// (fewer than k if r holds fewer). Throws std::invalid_argument if k > kMaxNeighbours.
  std::size_t nearest(const Eigen::Vector3d& p_map, std::size_t k, double max_distance,
                      std::vector<Eigen::Vector3d>& neighbours,
                      std::vector<double>* squared_distances = nullptr) const;

  /// Starts loading the voxel p_map falls in (a hint, no effect on results): a caller with a
  /// stream of queries hides the memory latency of the next one behind the current one.
  void prefetch(const Eigen::Vector3d& p_map) const {
    if (!inSearchGrid(p_map)) return;
    const std::int32_t slot = index_.find(coordOf(p_map));
    if (slot >= 0) prefetchSlot(slot);
  }

  std::size_t size() const { return point_count_; }         ///< points stored
  std::size_t voxelCount() const { return index_.size(); }  ///< voxels holding points
  /// Bytes held by the map's containers (capacity, not just use) [B].
  std::size_t memoryBytes() const;
  /// Every stored point in `map` (for inspection and tests; not for the per-sweep path).
  std::vector<Eigen::Vector3d> points() const;
  /// Removes everything and releases the memory.
  void clear();

  const LocalMapParams& params() const { return params_; }

 private:
  /// Book-keeping of a slot of the pool; the query path never reads it (see coords_).
  struct Voxel {
    VoxelKey coord;
    bool used = false;
    std::int32_t prev = -1;       ///< towards the most recently seen (LRU list)
    std::int32_t next = -1;       ///< towards the least recently seen
    std::uint64_t last_seen = 0;  ///< frame
  };
  struct Candidate;
  struct Neighbourhood;
  class Search;

  void initSearch();  ///< sets rings_
  VoxelKey coordOf(const Eigen::Vector3d& p) const { return voxelKeyOf(p, params_.voxel_size); }
  /// Far enough inside the key grid for a search around p (false for NaN too).
  bool inSearchGrid(const Eigen::Vector3d& p) const {
    return p.cwiseAbs().maxCoeff() < (kVoxelCoordLimit - kMaxSearchRings - 1) * params_.voxel_size;
  }
  Eigen::Vector3d originOf(const VoxelKey& c) const {
    return Eigen::Vector3d(c.x, c.y, c.z) * params_.voxel_size;
  }
  std::int32_t acquireVoxel(const VoxelKey& c, std::uint64_t frame, LocalMapInsertStats& stats);
  void touch(std::int32_t slot, std::uint64_t frame);
  void removeVoxel(std::int32_t slot);
  void unlink(std::int32_t slot);
  void pushFront(std::int32_t slot);
  void pruneRangeAndAge(const Eigen::Vector3d& p_map_vehicle, std::uint64_t frame,
                        LocalMapInsertStats& stats);
  bool addPoint(std::int32_t slot, const Eigen::Vector3d& p_map, LocalMapInsertStats& stats);
  /// The search behind nearest(): writes up to k points (and squared distances if asked).
  std::size_t search(const Eigen::Vector3d& p_map, std::size_t k, double max_distance,
                     Eigen::Vector3d* out, double* squared_distances) const;
  void scanVoxel(std::int32_t slot, const std::int32_t (&offset)[3], const Eigen::Vector3f& q_local,
                 Neighbourhood& hood) const;

  // Each slot's block in coords_: the point count (bits of a uint32), then the points as x, y, z
  // triples (at most max_points_per_voxel) relative to the voxel's origin. A voxel's points are
  // contiguous from its first byte: a voxel holds ~8 points on average, so a query reads one or
  // two cache lines of it where three split arrays of full capacity spanned six.
  std::uint32_t countOf(std::int32_t slot) const {
    std::uint32_t count = 0;
    std::memcpy(&count, &coords_[static_cast<std::size_t>(slot) * stride_], sizeof(count));
    return count;
  }
  void setCount(std::int32_t slot, std::uint32_t count) {
    std::memcpy(&coords_[static_cast<std::size_t>(slot) * stride_], &count, sizeof(count));
  }
  float* pointsOf(std::int32_t slot) {
    return &coords_[static_cast<std::size_t>(slot) * stride_ + 1];
  }
  const float* pointsOf(std::int32_t slot) const {
    return &coords_[static_cast<std::size_t>(slot) * stride_ + 1];
  }
  /// Starts loading the head of a slot's block: the count and the first 10 points (the rest of a
  /// fuller voxel follows sequentially).
  void prefetchSlot(std::int32_t slot) const {
    const char* block =
        reinterpret_cast<const char*>(&coords_[static_cast<std::size_t>(slot) * stride_]);
    __builtin_prefetch(block);
    if (stride_ * sizeof(float) > 64) __builtin_prefetch(block + 64);
  }

  LocalMapParams params_;
  double inv_voxel_size_ = 2.0;
  std::size_t stride_ = 61;  ///< floats per block: 1 + 3 * max_points_per_voxel
  std::int32_t rings_ = 2;   ///< ceil(max_search_radius / voxel_size)
  VoxelIndex index_;
  std::vector<Voxel> voxels_;                            ///< slot pool
  std::vector<float, HugePageAllocator<float>> coords_;  ///< stride_ floats per slot
  std::vector<std::int32_t> free_slots_;
  std::int32_t lru_head_ = -1;  ///< most recently seen
  std::int32_t lru_tail_ = -1;  ///< least recently seen
  std::size_t point_count_ = 0;
  std::uint64_t last_frame_ = 0;
  bool has_range_origin_ = false;
  Eigen::Vector3d range_origin_ =
      Eigen::Vector3d::Zero();  ///< vehicle position at the last range check
};

}  // namespace duloc::core
