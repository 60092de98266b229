// The parts of world generation, each adding one kind of structure to a World; called in a fixed
// order by generateWorld so that ids and random draws are deterministic.
#pragma once

#include <vector>

#include "duloc/sim/world/world.hpp"
#include "seeded_random.hpp"

namespace duloc::sim::detail {

/// Where the lanes run: y lanes at `cross_lane_x`, x lanes at `lane_y` (apron lanes first, then
/// the lane behind the quay, the aisles between block rows and the land-side lane).
struct YardGrid {
  std::vector<double> cross_lane_x;
  std::vector<double> lane_y;
  std::vector<double> yard_lane_y;  ///< behind-quay lane, aisles, land lane (lamp posts line them)
  double yard_start_y = 0.0;        ///< first block row's footprint edge
  double land_lane_y = 0.0;
};

/// Throws std::invalid_argument naming the layout field when the blocks do not fit the size.
YardGrid makeYardGrid(const WorldLayout& layout);
LaneGraph makeLanes(const YardGrid& grid);

void addQuay(World& world, Random& random);  // rails, bollards, quay cranes
void addYard(World& world, const YardGrid& grid,
             Random& random);  // blocks, stacks, curbs, gantry cranes
void addLampPosts(World& world, const YardGrid& grid);
void addLandSide(World& world, const YardGrid& grid, Random& random);  // buildings and fences

/// Empties round(share x blocks) yard blocks (at least one), in pairs of neighbours along a row
/// where they fit: stacks, slots (the rest renumbered) and gantry crane go, the curb stays.
void openBlocks(World& world, double share, Random& random);
/// Divides the quay into berths of about berth_length and moors a ship at each with probability
/// `occupancy`, leaving at least one berth empty when there are two or more.
void addBerths(World& world, double berth_length, double occupancy, Random& random);
/// A ship drawn for a berth (dimensions, position), and its shapes; object_id left 0.
Ship drawShip(const World& world, const Berth& berth, Random& random);
std::vector<Shape> shipShapes(const World& world, const Ship& ship);

/// Boxes of `length` along a straight line from `a` to `b`, each standing on the ground under
/// its own centre (long structures follow the terrain): `width` across, `height` above the
/// ground and `depth` below it [m].
std::vector<Shape> segmentedLine(const Terrain& terrain, const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b, double segment_length, double width,
                                 double height, double depth);

}  // namespace duloc::sim::detail
