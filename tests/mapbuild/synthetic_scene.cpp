// Ray casting against a ground plane and boxes (slab test).
#include "synthetic_scene.hpp"

#include <cmath>
#include <limits>

#include "duloc/common/angles.hpp"

namespace duloc::mapbuild::testing {
namespace {

/// Distance along the unit ray to the box, or infinity.
float hitBox(const Box& box, const Eigen::Vector3f& origin, const Eigen::Vector3f& dir) {
  float t_near = 0.0F;
  float t_far = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-9F) {
      if (origin[a] < box.min[a] || origin[a] > box.max[a])
        return std::numeric_limits<float>::infinity();
      continue;
    }
    float t0 = (box.min[a] - origin[a]) / dir[a];
    float t1 = (box.max[a] - origin[a]) / dir[a];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return std::numeric_limits<float>::infinity();
  }
  return t_near > 0.0F ? t_near : std::numeric_limits<float>::infinity();
}

}  // namespace

float castRay(const Scene& scene, const Eigen::Vector3f& origin, const Eigen::Vector3f& dir,
              float max_range, std::uint32_t* id) {
  float best = max_range;
  std::uint32_t best_id = 0xffffffffU;
  if (dir.z() < 0.0F) {
    const float t = (scene.ground_z - origin.z()) / dir.z();
    if (t > 0.0F && t < best) {
      best = t;
      best_id = 0;
    }
  }
  for (const Box& box : scene.boxes) {
    const float t = hitBox(box, origin, dir);
    if (t < best) {
      best = t;
      best_id = box.id;
    }
  }
  if (id) *id = best_id;
  return best;
}

std::vector<Eigen::Vector3f> rayDirections(const ScanPattern& pattern) {
  std::vector<Eigen::Vector3f> directions;
  for (int k = 0; k < pattern.azimuth_steps; ++k) {
    const float azimuth = 2.0F * static_cast<float>(M_PI) * static_cast<float>(k) /
                          static_cast<float>(pattern.azimuth_steps);
    for (const float elevation_deg : pattern.elevations_deg) {
      const float elevation = static_cast<float>(degToRad(elevation_deg));
      directions.emplace_back(std::cos(elevation) * std::cos(azimuth),
                              std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
    }
  }
  return directions;
}

DeskewedSweep scan(const Scene& scene, const Eigen::Vector3f& origin, const ScanPattern& pattern,
                   std::vector<std::uint32_t>* ids) {
  DeskewedSweep sweep;
  if (ids) ids->clear();
  std::uint32_t index = 0;
  for (const Eigen::Vector3f& dir : rayDirections(pattern)) {
    std::uint32_t id = 0;
    const float range = castRay(scene, origin, dir, pattern.max_range, &id);
    ++index;
    if (id == 0xffffffffU) continue;
    sweep.p_map.push_back(origin + range * dir);
    sweep.origin_map.push_back(origin);
    sweep.intensity.push_back(100.0F);
    sweep.source_index.push_back(index - 1);
    if (ids) ids->push_back(id);
  }
  return sweep;
}

}  // namespace duloc::mapbuild::testing
