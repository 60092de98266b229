// Prior-map plane lookup over the loaded tiles' voxel planes.
#include "duloc/core/prior_map.hpp"

#include <cmath>

namespace duloc::core {

PriorMap::PriorMap(const PriorMapParams& params) : params_(params) {}

VoxelKey PriorMap::voxelOf(const Eigen::Vector3d& p_map) const {
  return voxelKeyOf(p_map.cast<float>(), params_.voxel_size);
}

std::optional<PriorPlane> PriorMap::planeAt(const VoxelKey& voxel) const {
  const std::int32_t slot = index_.find(voxel);
  if (slot == VoxelIndex::kNotFound) return std::nullopt;
  return entries_[static_cast<std::size_t>(slot)].plane;
}

bool PriorMap::usable(const PriorPlane& plane) const {
  return plane.planarity >= params_.min_planarity && plane.point_count >= params_.min_points &&
         plane.thickness <= params_.max_thickness;
}

std::int32_t PriorMap::allocate(const Entry& entry) {
  if (!free_entries_.empty()) {
    const std::int32_t slot = free_entries_.back();
    free_entries_.pop_back();
    entries_[static_cast<std::size_t>(slot)] = entry;
    return slot;
  }
  entries_.push_back(entry);
  return static_cast<std::int32_t>(entries_.size() - 1);
}

void PriorMap::setTile(std::int32_t tile_tag, const std::vector<PriorPlane>& planes) {
  removeTile(tile_tag);
  std::vector<VoxelKey>& voxels = tiles_[tile_tag];
  voxels.reserve(planes.size());
  for (const PriorPlane& plane : planes) {
    if (!usable(plane)) continue;
    const VoxelKey voxel = voxelKeyOf(plane.centroid, params_.voxel_size);
    const std::int32_t held = index_.find(voxel);
    if (held != VoxelIndex::kNotFound) {  // a voxel another tile (or this one) already holds
      entries_[static_cast<std::size_t>(held)] = Entry{plane, tile_tag};
    } else {
      index_.insert(voxel, allocate(Entry{plane, tile_tag}));
    }
    voxels.push_back(voxel);
  }
}

void PriorMap::removeTile(std::int32_t tile_tag) {
  const auto it = tiles_.find(tile_tag);
  if (it == tiles_.end()) return;
  for (const VoxelKey& voxel : it->second) {
    const std::int32_t slot = index_.find(voxel);
    if (slot == VoxelIndex::kNotFound ||
        entries_[static_cast<std::size_t>(slot)].tile_tag != tile_tag)
      continue;
    index_.erase(voxel);
    free_entries_.push_back(slot);
  }
  tiles_.erase(it);
}

void PriorMap::prefetch(const Eigen::Vector3d& p_map) const {
  const std::int32_t slot = index_.find(voxelOf(p_map));
  if (slot >= 0) __builtin_prefetch(&entries_[static_cast<std::size_t>(slot)]);
}

std::optional<PriorMatch> PriorMap::findPlane(const Eigen::Vector3d& p_map) const {
  const Eigen::Vector3f p = p_map.cast<float>();
  const VoxelKey home = voxelKeyOf(p, params_.voxel_size);
  const auto v = static_cast<float>(params_.voxel_size);
  // The octant of neighbours on the side of the voxel the point is nearest to.
  const int step[3] = {p.x() - static_cast<float>(home.x) * v < 0.5f * v ? -1 : 1,
                       p.y() - static_cast<float>(home.y) * v < 0.5f * v ? -1 : 1,
                       p.z() - static_cast<float>(home.z) * v < 0.5f * v ? -1 : 1};
  const float max_centroid2 =
      static_cast<float>(params_.max_centroid_distance * params_.max_centroid_distance);
  const Entry* best = nullptr;
  float best_distance = 0.0f;
  // The eight voxels mostly share one or two index blocks: each block is probed once.
  std::uint64_t keys[8];
  const VoxelIndex::Block* blocks[8];
  int probed = 0;
  for (int dx = 0; dx <= 1; ++dx) {
    for (int dy = 0; dy <= 1; ++dy) {
      for (int dz = 0; dz <= 1; ++dz) {
        const VoxelKey voxel{home.x + dx * step[0], home.y + dy * step[1], home.z + dz * step[2]};
        const std::uint64_t key = VoxelIndex::blockKey(voxel);
        int b = 0;
        while (b < probed && keys[b] != key) ++b;
        if (b == probed) {
          keys[b] = key;
          blocks[b] = index_.block(key);
          ++probed;
        }
        const VoxelIndex::Block* block = blocks[b];
        if (block == nullptr) continue;
        const std::int32_t slot = block->slots[VoxelIndex::cellOf(voxel)];
        if (slot == VoxelIndex::kNotFound) continue;
        const Entry& entry = entries_[static_cast<std::size_t>(slot)];
        const PriorPlane& plane = entry.plane;
        const Eigen::Vector3f offset = p - plane.centroid;
        if (offset.squaredNorm() > max_centroid2) continue;
        const float distance = std::abs(plane.normal.dot(offset));
        if (best == nullptr || distance < best_distance) {
          best = &entry;
          best_distance = distance;
        }
      }
    }
  }
  if (best == nullptr) return std::nullopt;
  PriorMatch match;
  match.plane.normal = best->plane.normal.cast<double>();
  match.plane.point = best->plane.centroid.cast<double>();
  match.thickness = best->plane.thickness;
  match.tile_tag = best->tile_tag;
  return match;
}

}  // namespace duloc::core
