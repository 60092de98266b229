// Prior-map plane lookup over the loaded tiles' voxel planes.
#include "duloc/core/prior_map.hpp"

#include <cmath>

namespace duloc::core {

PriorMap::PriorMap(const PriorMapParams& params) : params_(params) {}

PriorMap::Key PriorMap::keyOf(const Eigen::Vector3f& p) const {
  const auto v = static_cast<float>(params_.voxel_size);
  return {static_cast<std::int32_t>(std::floor(p.x() / v)), static_cast<std::int32_t>(std::floor(p.y() / v)),
          static_cast<std::int32_t>(std::floor(p.z() / v))};
}

bool PriorMap::usable(const PriorPlane& plane) const {
  return plane.planarity >= params_.min_planarity && plane.point_count >= params_.min_points &&
         plane.thickness <= params_.max_thickness;
}

void PriorMap::setTile(std::int32_t tile_tag, const std::vector<PriorPlane>& planes) {
  removeTile(tile_tag);
  std::vector<Key>& keys = tiles_[tile_tag];
  keys.reserve(planes.size());
  for (const PriorPlane& plane : planes) {
    if (!usable(plane)) continue;
    const Key key = keyOf(plane.centroid);
    voxels_[key] = Entry{plane, tile_tag};
    keys.push_back(key);
  }
}

void PriorMap::removeTile(std::int32_t tile_tag) {
  const auto it = tiles_.find(tile_tag);
  if (it == tiles_.end()) return;
  for (const Key& key : it->second) {
    const auto voxel = voxels_.find(key);
    if (voxel != voxels_.end() && voxel->second.tile_tag == tile_tag) voxels_.erase(voxel);
  }
  tiles_.erase(it);
}

std::optional<PriorMatch> PriorMap::findPlane(const Eigen::Vector3d& p_map) const {
  const Eigen::Vector3f p = p_map.cast<float>();
  const Key home = keyOf(p);
  const auto v = static_cast<float>(params_.voxel_size);
  // The octant of neighbours on the side of the voxel the point is nearest to.
  const int step[3] = {p.x() - static_cast<float>(home.x) * v < 0.5f * v ? -1 : 1,
                       p.y() - static_cast<float>(home.y) * v < 0.5f * v ? -1 : 1,
                       p.z() - static_cast<float>(home.z) * v < 0.5f * v ? -1 : 1};
  const float max_centroid2 = static_cast<float>(params_.max_centroid_distance * params_.max_centroid_distance);
  const Entry* best = nullptr;
  float best_distance = 0.0f;
  for (int dx = 0; dx <= 1; ++dx) {
    for (int dy = 0; dy <= 1; ++dy) {
      for (int dz = 0; dz <= 1; ++dz) {
        const Key key{home.x + dx * step[0], home.y + dy * step[1], home.z + dz * step[2]};
        const auto it = voxels_.find(key);
        if (it == voxels_.end()) continue;
        const PriorPlane& plane = it->second.plane;
        const Eigen::Vector3f offset = p - plane.centroid;
        if (offset.squaredNorm() > max_centroid2) continue;
        const float distance = std::abs(plane.normal.dot(offset));
        if (best == nullptr || distance < best_distance) {
          best = &it->second;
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
