// Open areas: yard blocks left empty, so that the lanes pass aprons with little structure (a curb,
// the lamp posts of the aisles), where a LiDAR map matcher has least to hold on to.
#include <algorithm>
#include <cmath>
#include <set>

#include "world_builders.hpp"

namespace duloc::sim::detail {
namespace {

void emptyBlock(World& world, ContainerBlock& block) {
  for (const ContainerSlot& slot : world.slots) {
    if (slot.block == block.index && slot.object_id != 0) world.removeObject(slot.object_id);
  }
  if (block.gantry_crane_id != 0) {
    world.removeObject(block.gantry_crane_id);
    const std::uint32_t id = block.gantry_crane_id;
    world.cranes.erase(
        std::remove_if(world.cranes.begin(), world.cranes.end(),
                       [id](const CraneTrack& track) { return track.object_id == id; }),
        world.cranes.end());
    block.gantry_crane_id = 0;
  }
  world.open_areas.push_back({block.index, block.footprint});
}

}  // namespace

void openBlocks(World& world, double share, Random& random) {
  if (world.blocks.empty()) return;
  const int columns = world.layout.block_columns;
  const auto wanted = static_cast<std::size_t>(
      std::max(1LL, std::llround(share * static_cast<double>(world.blocks.size()))));
  std::set<int> chosen;
  while (chosen.size() < std::min(wanted, world.blocks.size())) {
    const int block = static_cast<int>(random.index(world.blocks.size()));
    chosen.insert(block);
    // Its neighbour along the row too: two blocks and the cross aisle between make a wide apron.
    const bool has_right = (block % columns) + 1 < columns;
    if (has_right && chosen.size() < wanted) chosen.insert(block + 1);
  }
  for (const int index : chosen) emptyBlock(world, world.blocks[static_cast<std::size_t>(index)]);
  world.slots.erase(
      std::remove_if(world.slots.begin(), world.slots.end(),
                     [&chosen](const ContainerSlot& slot) { return chosen.count(slot.block) > 0; }),
      world.slots.end());
  for (std::size_t i = 0; i < world.slots.size(); ++i)
    world.slots[i].index = static_cast<std::uint32_t>(i);
}

}  // namespace duloc::sim::detail
