// Stacks and cranes placed on the terrain.
#include "world_placement.hpp"

#include <algorithm>
#include <cmath>

#include "seeded_random.hpp"

namespace duloc::sim::detail {

QuayCraneSpec quayCraneSpec(const WorldLayout& layout) {
  QuayCraneSpec spec;
  spec.gauge = layout.quay_rail_gauge;
  return spec;
}

GantryCraneSpec gantryCraneSpec(const WorldLayout& layout) {
  GantryCraneSpec spec;
  spec.span = layout.block_width - 2.0;
  // The truck lane lies between the last container row and the legs on the +y side.
  const double rows_end =
      -0.5 * layout.block_width + layout.row_offset + layout.container_rows * layout.slot_width;
  spec.trolley_y = 0.5 * (rows_end + 0.5 * spec.span - 0.5 * spec.leg_size);
  return spec;
}

double groundUnder(const Terrain& terrain, const Eigen::Vector2d& centre,
                   const Eigen::Vector2d& size, double yaw) {
  const Eigen::Rotation2Dd rotation(yaw);
  double lowest = terrain.height(centre.x(), centre.y());
  for (const double sx : {-0.5, 0.5}) {
    for (const double sy : {-0.5, 0.5}) {
      const Eigen::Vector2d corner =
          centre + rotation * Eigen::Vector2d(sx * size.x(), sy * size.y());
      lowest = std::min(lowest, terrain.height(corner.x(), corner.y()));
    }
  }
  return lowest;
}

std::vector<Shape> stackShapes(const Terrain& terrain, const ContainerSlot& slot,
                               ContainerType type, int tiers, std::uint64_t seed) {
  Random random(seed);
  const Eigen::Vector3d size = containerSize(type);
  double bottom = groundUnder(terrain, slot.centre, size.head<2>(), slot.yaw);
  std::vector<Shape> shapes;
  for (int tier = 0; tier < tiers; ++tier) {
    // Real stacks are never perfectly aligned: a few centimetres and milliradians per tier.
    const Eigen::Vector2d offset(random.uniform(-0.04, 0.04), random.uniform(-0.03, 0.03));
    const double yaw = slot.yaw + random.uniform(-0.004, 0.004);
    const Eigen::Vector2d xy = slot.centre + Eigen::Rotation2Dd(slot.yaw) * offset;
    shapes.push_back(boxShape(Eigen::Vector3d(xy.x(), xy.y(), bottom + 0.5 * size.z()), size, yaw));
    bottom += size.z();
  }
  return shapes;
}

Eigen::Vector3d craneGroundPoint(const Terrain& terrain, const CraneTrack& track, double s) {
  const Eigen::Vector2d xy = track.pointAt(s);
  return Eigen::Vector3d(xy.x(), xy.y(), terrain.height(xy.x(), xy.y()));
}

std::vector<Shape> craneShapes(const World& world, const CraneTrack& track) {
  const std::vector<Shape> local = track.kind == ObjectKind::kQuayCrane
                                       ? quayCraneShapes(quayCraneSpec(world.layout))
                                       : gantryCraneShapes(gantryCraneSpec(world.layout));
  return placeShapes(local, craneGroundPoint(world.terrain, track, track.position), track.yaw());
}

std::vector<double> crossLaneXs(const World& world) {
  // The y lanes are the graph's vertical edges; their nodes share x.
  std::vector<double> xs;
  for (const auto& [a, b] : world.lanes.edges) {
    const Eigen::Vector2d& p = world.lanes.nodes[static_cast<std::size_t>(a)];
    const Eigen::Vector2d& q = world.lanes.nodes[static_cast<std::size_t>(b)];
    if (std::abs(p.x() - q.x()) < 1e-6) xs.push_back(p.x());
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(
      std::unique(xs.begin(), xs.end(), [](double a, double b) { return std::abs(a - b) < 1e-6; }),
      xs.end());
  return xs;
}

bool quayCranePositionValid(const World& world, const CraneTrack& track, double s,
                            const std::vector<double>& others) {
  const WorldLayout& layout = world.layout;
  const double half_extent = 0.5 * quayCraneSpec(layout).leg_spacing + 3.0;  // legs and bogies
  if (s < half_extent || s > track.length() - half_extent) return false;
  const double x = track.pointAt(s).x();
  for (const double lane_x : crossLaneXs(world)) {
    if (std::abs(x - lane_x) < layout.quay_crane_lane_clearance) return false;
  }
  return std::all_of(others.begin(), others.end(), [&](double other) {
    return std::abs(other - s) >= layout.quay_crane_min_spacing;
  });
}

}  // namespace duloc::sim::detail
