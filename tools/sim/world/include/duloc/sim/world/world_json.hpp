// world.json: the full description of one day's world (and its changes since the survey) for
// the evaluator, the map tools and people.
#pragma once

#include <string>

#include "duloc/sim/world/day_changes.hpp"
#include "duloc/sim/world/world.hpp"

namespace duloc::sim {

/// Writes preset, seed, bounds, terrain, lanes, objects (id, kind, static, changed, shapes),
/// blocks, slots, cranes and (when given) the day's changes. Deterministic bytes for one world.
/// Throws std::runtime_error naming the path if it cannot be written.
void writeWorldJson(const World& world, const DayChanges* changes, const std::string& path);

}  // namespace duloc::sim
