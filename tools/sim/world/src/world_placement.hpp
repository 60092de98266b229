// Placing movable things in a world, shared by the generator, the day changes and the actors:
// container stacks in slots, cranes on their tracks, and the crane specs a layout implies.
#pragma once

#include <cstdint>
#include <vector>

#include "duloc/sim/world/structure_shapes.hpp"
#include "duloc/sim/world/world.hpp"

namespace duloc::sim::detail {

QuayCraneSpec quayCraneSpec(const WorldLayout& layout);
GantryCraneSpec gantryCraneSpec(const WorldLayout& layout);

/// Lowest ground under the corners and centre of a yawed rectangle (so nothing floats) [m].
double groundUnder(const Terrain& terrain, const Eigen::Vector2d& centre,
                   const Eigen::Vector2d& size, double yaw);

/// Shapes of a stack of `tiers` containers in `slot`; `seed` jitters each tier by a few cm / mrad.
std::vector<Shape> stackShapes(const Terrain& terrain, const ContainerSlot& slot,
                               ContainerType type, int tiers, std::uint64_t seed);

/// Pose (ground point, yaw) of a crane standing at `s` on its track.
Eigen::Vector3d craneGroundPoint(const Terrain& terrain, const CraneTrack& track, double s);
/// Shapes in `map` of the crane of `track` standing at its current position.
std::vector<Shape> craneShapes(const World& world, const CraneTrack& track);

/// Cross-lane x positions (the y lanes), which quay crane legs must keep clear of.
std::vector<double> crossLaneXs(const World& world);
/// Whether a quay crane centred at track position `s` keeps its clearances to the cross lanes,
/// the rail ends and the other quay cranes at `others` (track positions).
bool quayCranePositionValid(const World& world, const CraneTrack& track, double s,
                            const std::vector<double>& others);

}  // namespace duloc::sim::detail
