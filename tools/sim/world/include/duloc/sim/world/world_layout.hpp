// The plan of a port: its size, the quay with its cranes, the grid of container blocks, the
// aisles the lanes run in, and the street furniture. A preset fills it; generateWorld builds it.
#pragma once

#include <string_view>

namespace duloc::sim {

enum class WorldPreset { kPort, kYard, kCustom };

/// "port", "yard" (and "custom" for hand-built worlds); parse throws std::invalid_argument.
std::string_view presetName(WorldPreset preset);
WorldPreset parsePreset(std::string_view name);

struct WorldLayout {
  double size_x = 300.0;  ///< extent along the quay [m]
  double size_y = 200.0;  ///< extent from the quay edge (y = 0) inland [m]

  // Quay: two crane rails parallel to the quay edge; lanes run between and behind them.
  double quay_rail_sea_y = 5.0;           ///< seaside crane rail [m]
  double quay_rail_gauge = 30.0;          ///< distance to the landside rail [m]
  double apron_lane_offset = 8.0;         ///< apron lanes this far inside each rail [m]
  double behind_quay_lane_offset = 12.0;  ///< lane behind the landside rail [m]
  int quay_cranes = 2;
  double quay_crane_min_spacing = 40.0;     ///< between crane centres [m]
  double quay_crane_lane_clearance = 29.0;  ///< crane centre to a cross lane [m]

  // Yard: block_rows x block_columns blocks, each container_rows x bays slots of 40 ft.
  int block_columns = 2;
  int block_rows = 2;
  int container_rows = 6;
  int bays = 8;
  double slot_length = 12.8;        ///< along the block [m]
  double slot_width = 2.84;         ///< across the block [m]
  double block_width = 25.0;        ///< footprint across, gantry crane and truck lane included [m]
  double block_end_margin = 3.0;    ///< footprint beyond the first and last bay [m]
  double row_offset = 2.2;          ///< first row's edge from the footprint edge [m]
  double aisle_width = 20.0;        ///< between block rows, an x lane in the middle [m]
  double cross_aisle_width = 24.0;  ///< between block columns, a y lane in the middle [m]
  double occupancy = 0.75;          ///< share of slots holding a stack
  double share_40ft = 0.6;          ///< share of stacks of 40 ft containers
  int max_tiers = 5;

  // Street furniture and land side.
  double lamp_spacing = 36.0;         ///< [m] along the aisles (regular on purpose)
  double lamp_height = 25.0;          ///< [m]
  double lamp_diameter = 0.4;         ///< [m]
  double lamp_aisle_offset = 6.5;     ///< from the lane centre line [m]
  double lamp_node_clearance = 16.0;  ///< no post this close to an intersection [m]
  double building_gap = 10.0;         ///< building zone starts this far beyond the land lane [m]
  double fence_inset = 1.0;           ///< perimeter fence inside the bounds [m]
  double fence_height = 2.4;          ///< [m]
  double bollard_spacing = 20.0;      ///< along the quay edge [m]
};

/// port: about 1540 m x 600 m (7 x 10 blocks of 6 x 14 slots, 10 quay cranes);
/// yard: about 300 m x 200 m (2 x 2 blocks of 6 x 8 slots, 2 quay cranes), for fast tests.
WorldLayout presetLayout(WorldPreset preset);

}  // namespace duloc::sim
