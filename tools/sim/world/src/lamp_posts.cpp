// High-mast lamp posts on a regular grid along the aisles: thin, tall and the same everywhere,
// which is exactly what makes a port hard to localize in.
#include <algorithm>
#include <cmath>

#include "world_builders.hpp"
#include "world_placement.hpp"

namespace duloc::sim::detail {
namespace {

bool nearAny(double value, const std::vector<double>& others, double clearance) {
  return std::any_of(others.begin(), others.end(),
                     [&](double o) { return std::abs(o - value) < clearance; });
}

void addPost(World& world, double x, double y) {
  const WorldLayout& layout = world.layout;
  const double ground = world.terrain.height(x, y);
  const double h = layout.lamp_height;
  world.addObject(ObjectKind::kLampPost,
                  {boxShape(Eigen::Vector3d(x, y, ground + 0.5 * (0.6 - kFoundationDepth)),
                            Eigen::Vector3d(0.8, 0.8, 0.6 + kFoundationDepth)),  // plinth
                   cylinderShape(Eigen::Vector3d(x, y, ground + 0.5 * h), layout.lamp_diameter, h),
                   boxShape(Eigen::Vector3d(x, y, ground + h + 0.3),
                            Eigen::Vector3d(2.0, 1.0, 0.6))});  // lamp head
}

}  // namespace

void addLampPosts(World& world, const YardGrid& grid) {
  const WorldLayout& layout = world.layout;
  const double spacing = layout.lamp_spacing;
  const double clearance = layout.lamp_node_clearance;
  const double x_first = grid.cross_lane_x.front();
  const double x_last = grid.cross_lane_x.back();
  // Along every yard x lane, on the inland side.
  for (const double lane_y : grid.yard_lane_y) {
    for (double x = std::ceil(x_first / spacing) * spacing; x <= x_last; x += spacing) {
      if (!nearAny(x, grid.cross_lane_x, clearance))
        addPost(world, x, lane_y + layout.lamp_aisle_offset);
    }
  }
  // Along every cross lane, between the behind-quay lane and the land lane.
  const double cross_offset = layout.lamp_aisle_offset + 1.5;
  const double y_first = grid.yard_lane_y.front();
  for (const double lane_x : grid.cross_lane_x) {
    for (double y = std::ceil(y_first / spacing) * spacing; y <= grid.land_lane_y; y += spacing) {
      if (!nearAny(y, grid.lane_y, clearance)) addPost(world, lane_x + cross_offset, y);
    }
  }
}

}  // namespace duloc::sim::detail
