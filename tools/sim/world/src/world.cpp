// World bookkeeping: the ground object, id allocation and lookup, crane track geometry.
#include "duloc/sim/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace duloc::sim {

double CraneTrack::yaw() const {
  const Eigen::Vector2d d = end - start;
  return std::atan2(d.y(), d.x());
}

Eigen::Vector2d CraneTrack::pointAt(double s) const {
  return start + (end - start).normalized() * s;
}

World::World(WorldPreset preset_in, std::uint64_t seed_in, const WorldLayout& layout_in,
             const Eigen::AlignedBox2d& bounds_in, const TerrainParams& terrain_params_in,
             std::uint64_t terrain_seed_in)
    : preset(preset_in),
      seed(seed_in),
      layout(layout_in),
      bounds(bounds_in),
      terrain_params(terrain_params_in),
      terrain_seed(terrain_seed_in),
      terrain(terrain_params_in, terrain_seed_in) {
  addObject(ObjectKind::kGround, {});
}

const WorldObject* World::find(std::uint32_t id) const {
  const auto it = std::lower_bound(
      objects.begin(), objects.end(), id,
      [](const WorldObject& object, std::uint32_t key) { return object.id < key; });
  return it != objects.end() && it->id == id ? &*it : nullptr;
}

WorldObject* World::find(std::uint32_t id) {
  return const_cast<WorldObject*>(static_cast<const World&>(*this).find(id));
}

std::uint32_t World::addObject(ObjectKind kind, std::vector<Shape> shapes) {
  WorldObject object;
  object.id = next_object_id++;
  object.kind = kind;
  object.is_static = isStaticKind(kind);
  object.shapes = std::move(shapes);
  objects.push_back(std::move(object));
  return objects.back().id;
}

void World::removeObject(std::uint32_t id) {
  const WorldObject* object = find(id);
  if (object == nullptr)
    throw std::invalid_argument("World::removeObject: no object with id " + std::to_string(id));
  if (object->kind == ObjectKind::kGround)
    throw std::invalid_argument("World::removeObject: the ground stays");
  objects.erase(objects.begin() + (object - objects.data()));
}

}  // namespace duloc::sim
