// Container blocks: slots with stacks of 20 ft / 40 ft containers, a curb around each block and
// one rubber-tyred gantry crane straddling it.
#include <array>

#include "world_builders.hpp"
#include "world_placement.hpp"

namespace duloc::sim::detail {
namespace {

constexpr double kCurbWidth = 0.3;           ///< [m]
constexpr double kCurbHeight = 0.15;         ///< [m] above the ground
constexpr double kGantryEndClearance = 5.0;  ///< crane centre to the block end [m]

void addCurb(World& world, const Eigen::AlignedBox2d& footprint) {
  const double m = 0.5 * kCurbWidth;
  const Eigen::Vector2d lo = footprint.min() - Eigen::Vector2d(m, m);
  const Eigen::Vector2d hi = footprint.max() + Eigen::Vector2d(m, m);
  std::vector<Shape> shapes;
  const std::array<Eigen::Vector2d, 4> corners = {lo, Eigen::Vector2d(hi.x(), lo.y()), hi,
                                                  Eigen::Vector2d(lo.x(), hi.y())};
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const std::vector<Shape> side =
        segmentedLine(world.terrain, corners[i], corners[(i + 1) % corners.size()], 4.0, kCurbWidth,
                      kCurbHeight, 0.2);
    shapes.insert(shapes.end(), side.begin(), side.end());
  }
  world.addObject(ObjectKind::kCurb, std::move(shapes));
}

void addSlots(World& world, int block, const Eigen::AlignedBox2d& footprint, Random& random) {
  const WorldLayout& layout = world.layout;
  for (int row = 0; row < layout.container_rows; ++row) {
    for (int bay = 0; bay < layout.bays; ++bay) {
      ContainerSlot slot;
      slot.index = static_cast<std::uint32_t>(world.slots.size());
      slot.block = block;
      slot.row = row;
      slot.bay = bay;
      slot.centre = Eigen::Vector2d(
          footprint.min().x() + layout.block_end_margin + (bay + 0.5) * layout.slot_length,
          footprint.min().y() + layout.row_offset + (row + 0.5) * layout.slot_width);
      if (random.chance(layout.occupancy)) {
        slot.container =
            random.chance(layout.share_40ft) ? ContainerType::k40ft : ContainerType::k20ft;
        slot.tiers = random.uniformInt(1, layout.max_tiers);
        slot.object_id =
            world.addObject(ObjectKind::kContainerStack,
                            stackShapes(world.terrain, slot, slot.container, slot.tiers,
                                        mixSeeds(world.seed, 0x51070000ULL + slot.index)));
      }
      world.slots.push_back(slot);
    }
  }
}

void addGantryCrane(World& world, ContainerBlock& block, Random& random) {
  CraneTrack track;
  track.kind = ObjectKind::kGantryCrane;
  track.block = block.index;
  const double y = block.footprint.center().y();
  track.start = Eigen::Vector2d(block.footprint.min().x() + kGantryEndClearance, y);
  track.end = Eigen::Vector2d(block.footprint.max().x() - kGantryEndClearance, y);
  track.position = random.uniform(0.0, track.length());
  track.object_id = world.addObject(ObjectKind::kGantryCrane, craneShapes(world, track));
  block.gantry_crane_id = track.object_id;
  world.cranes.push_back(track);
}

}  // namespace

void addYard(World& world, const YardGrid& grid, Random& random) {
  const WorldLayout& layout = world.layout;
  const double block_length = layout.bays * layout.slot_length + 2.0 * layout.block_end_margin;
  const double row_pitch = layout.block_width + layout.aisle_width;
  for (int r = 0; r < layout.block_rows; ++r) {
    for (int c = 0; c < layout.block_columns; ++c) {
      ContainerBlock block;
      block.index = static_cast<int>(world.blocks.size());
      const double x0 =
          grid.cross_lane_x[static_cast<std::size_t>(c)] + 0.5 * layout.cross_aisle_width;
      const double y0 = grid.yard_start_y + r * row_pitch;
      block.footprint = Eigen::AlignedBox2d(
          Eigen::Vector2d(x0, y0), Eigen::Vector2d(x0 + block_length, y0 + layout.block_width));
      addCurb(world, block.footprint);
      addSlots(world, block.index, block.footprint, random);
      addGantryCrane(world, block, random);
      world.blocks.push_back(block);
    }
  }
}

}  // namespace duloc::sim::detail
