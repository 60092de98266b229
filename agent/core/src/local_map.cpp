// The local map's voxel pool: insertion with the spacing rule, LRU / range / age eviction, and the
// exact k-NN search over the voxels that can hold a point nearer than the current k-th.
#include "duloc/core/local_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace duloc::core {
namespace {

void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("LocalMapParams.") + field + " must be " + rule);
}

/// Grows a pool vector by one block without ever reserving beyond the capacity bound.
template <typename T>
void growBounded(std::vector<T>& v, std::size_t block, std::size_t max_blocks) {
  if (v.size() + block > v.capacity()) {
    const std::size_t blocks = std::max<std::size_t>(64, 2 * (v.capacity() / block));
    v.reserve(std::min(blocks, max_blocks) * block);
  }
  v.resize(v.size() + block);
}

}  // namespace

void LocalMapParams::validate() const {
  require(std::isfinite(voxel_size) && voxel_size > 0.0, "voxel_size", "> 0 [m]");
  require(max_points_per_voxel >= 1 && max_points_per_voxel <= 4096, "max_points_per_voxel",
          "in [1, 4096]");
  require(std::isfinite(min_point_spacing) && min_point_spacing >= 0.0, "min_point_spacing", ">= 0 [m]");
  require(max_voxels >= 1 && max_voxels < (std::size_t{1} << 30), "max_voxels", "in [1, 2^30)");
  require(max_range > 0.0, "max_range", "> 0 [m]");
  require(std::isfinite(range_check_travel) && range_check_travel >= 0.0, "range_check_travel",
          ">= 0 [m]");
  require(std::isfinite(max_search_radius) && max_search_radius > 0.0, "max_search_radius", "> 0 [m]");
}

/// A neighbour candidate: squared distance in voxel-local float coordinates and where it lives.
struct LocalMap::Candidate {
  float distance_sq = 0.0f;
  std::int32_t slot = -1;
  std::uint32_t index = 0;
};

LocalMap::LocalMap(const LocalMapParams& params) : params_(params) {
  params_.validate();
  inv_voxel_size_ = 1.0 / params_.voxel_size;
  stride_ = 3 * params_.max_points_per_voxel;
}

VoxelCoord LocalMap::coordOf(const Eigen::Vector3d& p) const {
  return VoxelCoord{static_cast<std::int32_t>(std::floor(p.x() * inv_voxel_size_)),
                    static_cast<std::int32_t>(std::floor(p.y() * inv_voxel_size_)),
                    static_cast<std::int32_t>(std::floor(p.z() * inv_voxel_size_))};
}

Eigen::Vector3d LocalMap::originOf(const VoxelCoord& c) const {
  return Eigen::Vector3d(c.x, c.y, c.z) * params_.voxel_size;
}

void LocalMap::unlink(std::int32_t slot) {
  Voxel& v = voxels_[static_cast<std::size_t>(slot)];
  if (v.prev >= 0) voxels_[static_cast<std::size_t>(v.prev)].next = v.next;
  else lru_head_ = v.next;
  if (v.next >= 0) voxels_[static_cast<std::size_t>(v.next)].prev = v.prev;
  else lru_tail_ = v.prev;
  v.prev = v.next = -1;
}

void LocalMap::touch(std::int32_t slot, std::uint64_t frame) {
  Voxel& v = voxels_[static_cast<std::size_t>(slot)];
  v.last_seen = frame;
  if (lru_head_ == slot) return;
  if (v.prev >= 0) unlink(slot);  // a voxel other than the head is in the list iff it has a prev
  v.next = lru_head_;
  if (lru_head_ >= 0) voxels_[static_cast<std::size_t>(lru_head_)].prev = slot;
  lru_head_ = slot;
  if (lru_tail_ < 0) lru_tail_ = slot;
}

void LocalMap::removeVoxel(std::int32_t slot) {
  Voxel& v = voxels_[static_cast<std::size_t>(slot)];
  unlink(slot);
  index_.erase(v.key);
  point_count_ -= v.count;
  v = Voxel{};
  free_slots_.push_back(slot);
}

std::int32_t LocalMap::acquireVoxel(const VoxelCoord& c, std::uint64_t frame, LocalMapInsertStats& stats) {
  if (free_slots_.empty()) {
    if (voxels_.size() < params_.max_voxels) {
      growBounded(voxels_, 1, params_.max_voxels);
      growBounded(coords_, stride_, params_.max_voxels);
      free_slots_.push_back(static_cast<std::int32_t>(voxels_.size() - 1));
    } else {
      removeVoxel(lru_tail_);  // capacity: the least recently seen voxel makes room
      ++stats.evicted_voxels;
    }
  }
  const std::int32_t slot = free_slots_.back();
  free_slots_.pop_back();
  Voxel& v = voxels_[static_cast<std::size_t>(slot)];
  v.key = packVoxelKey(c);
  v.coord = c;
  v.count = 0;
  index_.insert(v.key, slot);
  touch(slot, frame);
  return slot;
}

void LocalMap::pruneRangeAndAge(const Eigen::Vector3d& p_map_vehicle, std::uint64_t frame,
                                LocalMapInsertStats& stats) {
  if (params_.max_age_frames > 0) {
    while (lru_tail_ >= 0 &&
           frame - voxels_[static_cast<std::size_t>(lru_tail_)].last_seen > params_.max_age_frames) {
      removeVoxel(lru_tail_);
      ++stats.evicted_voxels;
    }
  }
  if (has_range_origin_ && (p_map_vehicle - range_origin_).norm() < params_.range_check_travel) return;
  has_range_origin_ = true;
  range_origin_ = p_map_vehicle;
  const double half = 0.5 * params_.voxel_size;
  const double range_sq = params_.max_range * params_.max_range;
  for (std::int32_t slot = lru_head_; slot >= 0;) {
    const Voxel& v = voxels_[static_cast<std::size_t>(slot)];
    const std::int32_t next = v.next;
    const Eigen::Vector3d centre = originOf(v.coord) + Eigen::Vector3d::Constant(half);
    if ((centre - p_map_vehicle).squaredNorm() > range_sq) {
      removeVoxel(slot);
      ++stats.evicted_voxels;
    }
    slot = next;
  }
}

bool LocalMap::addPoint(std::int32_t slot, const Eigen::Vector3d& p_map, LocalMapInsertStats& stats) {
  Voxel& v = voxels_[static_cast<std::size_t>(slot)];
  const std::size_t n = params_.max_points_per_voxel;
  if (v.count >= n) {
    ++stats.rejected_full;
    return false;
  }
  const Eigen::Vector3f local = (p_map - originOf(v.coord)).cast<float>();
  float* xs = coordsOf(slot);
  float* ys = xs + n;
  float* zs = ys + n;
  const auto spacing_sq = static_cast<float>(params_.min_point_spacing * params_.min_point_spacing);
  for (std::uint32_t i = 0; i < v.count; ++i) {
    const float dx = xs[i] - local.x();
    const float dy = ys[i] - local.y();
    const float dz = zs[i] - local.z();
    if (dx * dx + dy * dy + dz * dz < spacing_sq) {
      ++stats.rejected_spacing;
      return false;
    }
  }
  xs[v.count] = local.x();
  ys[v.count] = local.y();
  zs[v.count] = local.z();
  ++v.count;
  ++point_count_;
  ++stats.added;
  return true;
}

LocalMapInsertStats LocalMap::insert(const std::vector<Eigen::Vector3d>& points_map,
                                     const Eigen::Vector3d& p_map_vehicle, std::uint64_t frame) {
  if (frame < last_frame_) {
    throw std::invalid_argument("LocalMap::insert: frame " + std::to_string(frame) +
                                " is older than the last inserted frame " + std::to_string(last_frame_));
  }
  if (!p_map_vehicle.allFinite()) throw std::invalid_argument("LocalMap::insert: p_map_vehicle is not finite");
  last_frame_ = frame;
  LocalMapInsertStats stats;
  pruneRangeAndAge(p_map_vehicle, frame, stats);
  const double range_sq = params_.max_range * params_.max_range;
  const double limit = (kVoxelCoordLimit - 1) * params_.voxel_size;
  std::uint64_t cached_key = kEmptyVoxelKey;
  std::int32_t cached_slot = -1;
  for (const Eigen::Vector3d& p : points_map) {
    // The negated test also rejects NaN.
    if (!((p - p_map_vehicle).squaredNorm() <= range_sq) || !(p.cwiseAbs().maxCoeff() < limit)) {
      ++stats.rejected_range;
      continue;
    }
    const VoxelCoord c = coordOf(p);
    const std::uint64_t key = packVoxelKey(c);
    if (key != cached_key) {
      cached_key = key;
      cached_slot = index_.find(key);
      if (cached_slot < 0) cached_slot = acquireVoxel(c, frame, stats);
      else touch(cached_slot, frame);
    }
    addPoint(cached_slot, p, stats);
  }
  return stats;
}

void LocalMap::scanVoxel(std::int32_t slot, const Eigen::Vector3d& p_map, std::size_t k, Candidate* best,
                         std::size_t& found) const {
  const Voxel& v = voxels_[static_cast<std::size_t>(slot)];
  const Eigen::Vector3f q = (p_map - originOf(v.coord)).cast<float>();
  const std::size_t n = params_.max_points_per_voxel;
  const float* xs = coordsOf(slot);
  const float* ys = xs + n;
  const float* zs = ys + n;
  for (std::uint32_t i = 0; i < v.count; ++i) {
    const float dx = xs[i] - q.x();
    const float dy = ys[i] - q.y();
    const float dz = zs[i] - q.z();
    const float d2 = dx * dx + dy * dy + dz * dz;
    // best[k-1] holds the search radius while the set is not full (see nearest()).
    if (d2 >= best[k - 1].distance_sq && (found == k || d2 > best[k - 1].distance_sq)) continue;
    std::size_t j = std::min(found, k - 1);
    for (; j > 0 && best[j - 1].distance_sq > d2; --j) best[j] = best[j - 1];
    best[j] = Candidate{d2, slot, i};
    if (found < k) ++found;
  }
}

std::size_t LocalMap::nearest(const Eigen::Vector3d& p_map, std::size_t k, double max_distance,
                              std::vector<Eigen::Vector3d>& neighbours,
                              std::vector<double>* squared_distances) const {
  if (k > kMaxNeighbours) {
    throw std::invalid_argument("LocalMap::nearest: k = " + std::to_string(k) + " exceeds kMaxNeighbours");
  }
  neighbours.clear();
  if (squared_distances != nullptr) squared_distances->clear();
  const double radius = std::min(max_distance, params_.max_search_radius);
  if (k == 0 || !(radius > 0.0) || index_.size() == 0 || !p_map.allFinite()) return 0;

  // While fewer than k are found, the slots past `found` hold the squared radius as the bound, so
  // best[k-1] is always the distance a candidate has to beat.
  Candidate best[kMaxNeighbours];
  const auto radius_sq = static_cast<float>(radius * radius);
  for (std::size_t i = 0; i < k; ++i) best[i].distance_sq = radius_sq;
  std::size_t found = 0;

  const VoxelCoord home = coordOf(p_map);
  const std::int32_t home_slot = index_.find(packVoxelKey(home));
  if (home_slot >= 0) scanVoxel(home_slot, p_map, k, best, found);

  // Only voxels whose box is nearer than the current bound can improve the set.
  const double bound = std::sqrt(static_cast<double>(best[k - 1].distance_sq));
  const VoxelCoord lo = coordOf(p_map - Eigen::Vector3d::Constant(bound));
  const VoxelCoord hi = coordOf(p_map + Eigen::Vector3d::Constant(bound));
  const double s = params_.voxel_size;
  for (std::int32_t x = lo.x; x <= hi.x; ++x) {
    const double ex = std::max({x * s - p_map.x(), 0.0, p_map.x() - (x + 1) * s});
    for (std::int32_t y = lo.y; y <= hi.y; ++y) {
      const double ey = std::max({y * s - p_map.y(), 0.0, p_map.y() - (y + 1) * s});
      for (std::int32_t z = lo.z; z <= hi.z; ++z) {
        if (x == home.x && y == home.y && z == home.z) continue;
        const double ez = std::max({z * s - p_map.z(), 0.0, p_map.z() - (z + 1) * s});
        const auto box_sq = static_cast<float>(ex * ex + ey * ey + ez * ez);
        if (box_sq > best[k - 1].distance_sq) continue;
        const std::int32_t slot = index_.find(packVoxelKey(VoxelCoord{x, y, z}));
        if (slot >= 0) scanVoxel(slot, p_map, k, best, found);
      }
    }
  }

  for (std::size_t i = 0; i < found; ++i) {
    const Voxel& v = voxels_[static_cast<std::size_t>(best[i].slot)];
    const float* xs = coordsOf(best[i].slot);
    const std::size_t n = params_.max_points_per_voxel;
    const Eigen::Vector3d local(xs[best[i].index], xs[n + best[i].index], xs[2 * n + best[i].index]);
    neighbours.push_back(originOf(v.coord) + local);
    if (squared_distances != nullptr) squared_distances->push_back((neighbours.back() - p_map).squaredNorm());
  }
  return found;
}

std::size_t LocalMap::memoryBytes() const {
  return sizeof(*this) + index_.memoryBytes() + voxels_.capacity() * sizeof(Voxel) +
         coords_.capacity() * sizeof(float) + free_slots_.capacity() * sizeof(std::int32_t);
}

std::vector<Eigen::Vector3d> LocalMap::points() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(point_count_);
  const std::size_t n = params_.max_points_per_voxel;
  for (std::size_t slot = 0; slot < voxels_.size(); ++slot) {
    const Voxel& v = voxels_[slot];
    if (v.key == kEmptyVoxelKey) continue;
    const float* xs = coordsOf(static_cast<std::int32_t>(slot));
    for (std::uint32_t i = 0; i < v.count; ++i) {
      out.push_back(originOf(v.coord) + Eigen::Vector3d(xs[i], xs[n + i], xs[2 * n + i]));
    }
  }
  return out;
}

void LocalMap::clear() {
  index_.clear();
  std::vector<Voxel>().swap(voxels_);
  std::vector<float>().swap(coords_);
  std::vector<std::int32_t>().swap(free_slots_);
  lru_head_ = lru_tail_ = -1;
  point_count_ = 0;
  last_frame_ = 0;
  has_range_origin_ = false;
}

}  // namespace duloc::core
