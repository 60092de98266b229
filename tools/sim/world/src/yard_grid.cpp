// The grid of aisles between container blocks, and the lane graph along it.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "world_builders.hpp"

namespace duloc::sim::detail {

YardGrid makeYardGrid(const WorldLayout& layout) {
  if (layout.block_columns < 1 || layout.block_rows < 1 || layout.bays < 1 ||
      layout.container_rows < 1) {
    throw std::invalid_argument(
        "world layout: block_columns, block_rows, bays and container_rows must be >= 1");
  }
  YardGrid grid;
  const double block_length = layout.bays * layout.slot_length + 2.0 * layout.block_end_margin;
  const double column_pitch = block_length + layout.cross_aisle_width;
  const double lanes_span = layout.block_columns * column_pitch;
  const double x0 = 0.5 * (layout.size_x - lanes_span);
  if (x0 < layout.fence_inset + 0.5 * layout.cross_aisle_width) {
    throw std::invalid_argument("world layout: size_x " + std::to_string(layout.size_x) +
                                " m is too small for " + std::to_string(layout.block_columns) +
                                " block columns of " + std::to_string(layout.bays) + " bays");
  }
  for (int c = 0; c <= layout.block_columns; ++c)
    grid.cross_lane_x.push_back(x0 + c * column_pitch);

  const double rail_land_y = layout.quay_rail_sea_y + layout.quay_rail_gauge;
  grid.lane_y = {layout.quay_rail_sea_y + layout.apron_lane_offset,
                 rail_land_y - layout.apron_lane_offset};
  const double behind_quay = rail_land_y + layout.behind_quay_lane_offset;
  grid.yard_start_y = behind_quay + 0.5 * layout.aisle_width;
  const double row_pitch = layout.block_width + layout.aisle_width;
  grid.yard_lane_y.push_back(behind_quay);
  for (int r = 1; r <= layout.block_rows; ++r)
    grid.yard_lane_y.push_back(grid.yard_start_y + r * row_pitch - 0.5 * layout.aisle_width);
  grid.land_lane_y = grid.yard_lane_y.back();
  grid.lane_y.insert(grid.lane_y.end(), grid.yard_lane_y.begin(), grid.yard_lane_y.end());
  const double needed_y = grid.land_lane_y + layout.building_gap + 15.0 + layout.fence_inset + 7.0;
  if (needed_y > layout.size_y) {
    throw std::invalid_argument("world layout: size_y " + std::to_string(layout.size_y) +
                                " m is too small for " + std::to_string(layout.block_rows) +
                                " block rows (needs " + std::to_string(needed_y) + " m)");
  }
  return grid;
}

LaneGraph makeLanes(const YardGrid& grid) {
  LaneGraph lanes;
  const int nx = static_cast<int>(grid.cross_lane_x.size());
  const int ny = static_cast<int>(grid.lane_y.size());
  for (const double y : grid.lane_y) {
    for (const double x : grid.cross_lane_x) lanes.nodes.emplace_back(x, y);
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int node = j * nx + i;
      if (i + 1 < nx) lanes.edges.emplace_back(node, node + 1);
      if (j + 1 < ny) lanes.edges.emplace_back(node, node + nx);
    }
  }
  return lanes;
}

std::vector<Shape> segmentedLine(const Terrain& terrain, const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b, double segment_length, double width,
                                 double height, double depth) {
  const Eigen::Vector2d delta = b - a;
  const double length = delta.norm();
  const int count = std::max(1, static_cast<int>(std::ceil(length / segment_length)));
  const double piece = length / count;
  const double yaw = std::atan2(delta.y(), delta.x());
  std::vector<Shape> shapes;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d centre = a + delta * ((i + 0.5) / count);
    const double ground = terrain.height(centre.x(), centre.y());
    shapes.push_back(
        boxShape(Eigen::Vector3d(centre.x(), centre.y(), ground + 0.5 * (height - depth)),
                 Eigen::Vector3d(piece, width, height + depth), yaw));
  }
  return shapes;
}

}  // namespace duloc::sim::detail
