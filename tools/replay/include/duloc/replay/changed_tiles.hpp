// Which prior-map tiles the drive day changed, from the simulator's record (world.json of the
// drive: the changed container slots and the changed objects such as cranes moved on their
// rails). A tile is changed when a changed thing's footprint overlaps it. The ground truth the
// monitor's MAP_STALE alerts are scored against.
#pragma once

#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace duloc::replay {

/// Tile name -> number of changed things overlapping it. Throws std::runtime_error naming the
/// missing key when the document is not a drive-day world description.
std::map<std::string, int> changedTiles(const nlohmann::json& world, double tile_size_m);

}  // namespace duloc::replay
