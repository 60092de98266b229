// Builds the static port world from a layout and a seed: terrain, quay and cranes, container
// blocks and stacks, gantry cranes, lamp posts, buildings, fences, curbs and the lane graph.
#pragma once

#include <cstdint>

#include "duloc/sim/world/world.hpp"

namespace duloc::sim {

/// Deterministic: the same preset and seed give the same world, byte for byte in world.json.
World generateWorld(WorldPreset preset, std::uint64_t seed);
/// As above for a custom layout; throws std::invalid_argument naming the layout field that does
/// not fit (e.g. more blocks than size_x allows).
World generateWorld(const WorldLayout& layout, WorldPreset preset, std::uint64_t seed);

}  // namespace duloc::sim
