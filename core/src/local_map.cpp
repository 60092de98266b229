// The local map's voxel pool: insertion with the spacing rule, and LRU / range / age eviction.
// (The k-NN search is in local_map_search.cpp.)
#include "duloc/core/local_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace duloc::core {
namespace {

void require(bool ok, const char* field, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("LocalMapParams.") + field + " must be " + rule);
}

/// Grows a pool vector by one block without ever reserving beyond the capacity bound.
template <typename Vector>
void growBounded(Vector& v, std::size_t block, std::size_t max_blocks) {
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
  require(std::isfinite(min_point_spacing) && min_point_spacing >= 0.0, "min_point_spacing",
          ">= 0 [m]");
  require(max_voxels >= 1 && max_voxels < (std::size_t{1} << 30), "max_voxels", "in [1, 2^30)");
  require(max_range > 0.0, "max_range", "> 0 [m]");
  require(std::isfinite(range_check_travel) && range_check_travel >= 0.0, "range_check_travel",
          ">= 0 [m]");
  require(std::isfinite(max_search_radius) && max_search_radius > 0.0 &&
              max_search_radius <= kMaxSearchRings * voxel_size,
          "max_search_radius", "> 0 and <= kMaxSearchRings * voxel_size [m]");
}

LocalMap::LocalMap(const LocalMapParams& params) : params_(params) {
  params_.validate();
  inv_voxel_size_ = 1.0 / params_.voxel_size;
  stride_ = 1 + 3 * params_.max_points_per_voxel;
  initSearch();
}

void LocalMap::unlink(std::int32_t slot) {
  Voxel& v = voxels_[static_cast<std::size_t>(slot)];
  if (v.prev >= 0)
    voxels_[static_cast<std::size_t>(v.prev)].next = v.next;
  else
    lru_head_ = v.next;
  if (v.next >= 0)
    voxels_[static_cast<std::size_t>(v.next)].prev = v.prev;
  else
    lru_tail_ = v.prev;
  v.prev = v.next = -1;
}

void LocalMap::pushFront(std::int32_t slot) {
  Voxel& v = voxels_[static_cast<std::size_t>(slot)];
  v.prev = -1;
  v.next = lru_head_;
  if (lru_head_ >= 0) voxels_[static_cast<std::size_t>(lru_head_)].prev = slot;
  lru_head_ = slot;
  if (lru_tail_ < 0) lru_tail_ = slot;
}

void LocalMap::touch(std::int32_t slot, std::uint64_t frame) {
  Voxel& v = voxels_[static_cast<std::size_t>(slot)];
  // Seen already in this frame: it is among this frame's voxels at the head, where order is moot.
  if (v.last_seen == frame) return;
  v.last_seen = frame;
  if (lru_head_ == slot) return;
  unlink(slot);
  pushFront(slot);
}

void LocalMap::removeVoxel(std::int32_t slot) {
  Voxel& v = voxels_[static_cast<std::size_t>(slot)];
  unlink(slot);
  index_.erase(v.coord);
  point_count_ -= countOf(slot);
  setCount(slot, 0);
  v = Voxel{};
  free_slots_.push_back(slot);
}

std::int32_t LocalMap::acquireVoxel(const VoxelKey& c, std::uint64_t frame,
                                    LocalMapInsertStats& stats) {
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
  v.coord = c;
  v.used = true;
  v.last_seen = frame;
  setCount(slot, 0);
  index_.insert(c, slot);
  pushFront(slot);
  return slot;
}

void LocalMap::pruneRangeAndAge(const Eigen::Vector3d& p_map_vehicle, std::uint64_t frame,
                                LocalMapInsertStats& stats) {
  if (params_.max_age_frames > 0) {
    while (lru_tail_ >= 0 && frame - voxels_[static_cast<std::size_t>(lru_tail_)].last_seen >
                                 params_.max_age_frames) {
      removeVoxel(lru_tail_);
      ++stats.evicted_voxels;
    }
  }
  if (has_range_origin_ && (p_map_vehicle - range_origin_).norm() < params_.range_check_travel)
    return;
  has_range_origin_ = true;
  range_origin_ = p_map_vehicle;
  const double half = 0.5 * params_.voxel_size;
  const double range_sq = params_.max_range * params_.max_range;
  // The pool in memory order, not the LRU list: a sequential pass instead of a pointer chase.
  for (std::size_t slot = 0; slot < voxels_.size(); ++slot) {
    const Voxel& v = voxels_[slot];
    if (!v.used) continue;
    const Eigen::Vector3d centre = originOf(v.coord) + Eigen::Vector3d::Constant(half);
    if ((centre - p_map_vehicle).squaredNorm() > range_sq) {
      removeVoxel(static_cast<std::int32_t>(slot));
      ++stats.evicted_voxels;
    }
  }
}

bool LocalMap::addPoint(std::int32_t slot, const Eigen::Vector3d& p_map,
                        LocalMapInsertStats& stats) {
  const std::uint32_t count = countOf(slot);
  if (count >= params_.max_points_per_voxel) {
    ++stats.rejected_full;
    return false;
  }
  const Eigen::Vector3f local =
      (p_map - originOf(voxels_[static_cast<std::size_t>(slot)].coord)).cast<float>();
  float* xyz = pointsOf(slot);
  const auto spacing_sq = static_cast<float>(params_.min_point_spacing * params_.min_point_spacing);
  for (std::uint32_t i = 0; i < count; ++i) {
    const float dx = xyz[3 * i] - local.x();
    const float dy = xyz[3 * i + 1] - local.y();
    const float dz = xyz[3 * i + 2] - local.z();
    if (dx * dx + dy * dy + dz * dz < spacing_sq) {
      ++stats.rejected_spacing;
      return false;
    }
  }
  xyz[3 * count] = local.x();
  xyz[3 * count + 1] = local.y();
  xyz[3 * count + 2] = local.z();
  setCount(slot, count + 1);
  ++point_count_;
  ++stats.added;
  return true;
}

LocalMapInsertStats LocalMap::insert(const std::vector<Eigen::Vector3d>& points_map,
                                     const Eigen::Vector3d& p_map_vehicle, std::uint64_t frame) {
  if (frame < last_frame_) {
    throw std::invalid_argument("LocalMap::insert: frame " + std::to_string(frame) +
                                " is older than the last inserted frame " +
                                std::to_string(last_frame_));
  }
  if (!p_map_vehicle.allFinite())
    throw std::invalid_argument("LocalMap::insert: p_map_vehicle is not finite");
  last_frame_ = frame;
  LocalMapInsertStats stats;
  pruneRangeAndAge(p_map_vehicle, frame, stats);
  const double range_sq = params_.max_range * params_.max_range;
  const double limit = (kVoxelCoordLimit - 1) * params_.voxel_size;
  const auto storable = [&](const Eigen::Vector3d& p) {  // false for NaN too
    return (p - p_map_vehicle).squaredNorm() <= range_sq && p.cwiseAbs().maxCoeff() < limit;
  };
  std::uint64_t cached_key = kEmptyKey;
  std::int32_t cached_slot = -1;
  for (const Eigen::Vector3d& p : points_map) {
    if (!storable(p)) {
      ++stats.rejected_range;
      continue;
    }
    const VoxelKey c = coordOf(p);
    const std::uint64_t key = packVoxelKey(c);
    if (key != cached_key) {
      cached_key = key;
      cached_slot = index_.find(c);
      if (cached_slot < 0)
        cached_slot = acquireVoxel(c, frame, stats);
      else
        touch(cached_slot, frame);
    }
    addPoint(cached_slot, p, stats);
  }
  return stats;
}

std::size_t LocalMap::memoryBytes() const {
  return sizeof(*this) + index_.memoryBytes() + voxels_.capacity() * sizeof(Voxel) +
         coords_.capacity() * sizeof(float) + free_slots_.capacity() * sizeof(std::int32_t);
}

std::vector<Eigen::Vector3d> LocalMap::points() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(point_count_);
  for (std::size_t slot = 0; slot < voxels_.size(); ++slot) {
    const Voxel& v = voxels_[slot];
    if (!v.used) continue;
    const auto s = static_cast<std::int32_t>(slot);
    const float* xyz = pointsOf(s);
    for (std::uint32_t i = 0; i < countOf(s); ++i) {
      out.push_back(originOf(v.coord) +
                    Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]));
    }
  }
  return out;
}

void LocalMap::clear() {
  index_.clear();
  std::vector<Voxel>().swap(voxels_);
  decltype(coords_)().swap(coords_);
  std::vector<std::int32_t>().swap(free_slots_);
  lru_head_ = lru_tail_ = -1;
  point_count_ = 0;
  last_frame_ = 0;
  has_range_origin_ = false;
}

}  // namespace duloc::core
