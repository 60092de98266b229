// The land side behind the yard: offices and workshops of random size in a row, and the
// perimeter fence on the three land sides (the quay edge is open water).
#include <algorithm>
#include <array>

#include "world_builders.hpp"
#include "world_placement.hpp"

namespace duloc::sim::detail {
namespace {

constexpr double kFenceThickness = 0.06;        ///< [m]
constexpr double kFenceSegment = 6.0;           ///< panel length [m]
constexpr double kBuildingBackClearance = 7.0;  ///< from the back fence [m]

Shape blockOnGround(const Terrain& terrain, const Eigen::Vector2d& centre,
                    const Eigen::Vector2d& size, double bottom_extra, double height) {
  const double ground = groundUnder(terrain, centre, size, 0.0) - kFoundationDepth;
  const double top = terrain.height(centre.x(), centre.y()) + bottom_extra + height;
  return boxShape(Eigen::Vector3d(centre.x(), centre.y(), 0.5 * (ground + top)),
                  Eigen::Vector3d(size.x(), size.y(), top - ground));
}

void addBuilding(World& world, const Eigen::Vector2d& centre, const Eigen::Vector2d& size,
                 double height, bool workshop, Random& random) {
  std::vector<Shape> shapes{blockOnGround(world.terrain, centre, size, 0.0, height)};
  const double ground = world.terrain.height(centre.x(), centre.y());
  if (workshop) {
    // A taller hall over one half: the crane bay of the workshop.
    const Eigen::Vector2d hall_size(0.5 * size.x(), size.y());
    const Eigen::Vector2d hall_centre =
        centre + Eigen::Vector2d(random.chance(0.5) ? 0.25 : -0.25, 0.0).cwiseProduct(size);
    shapes.push_back(blockOnGround(world.terrain, hall_centre, hall_size, 0.0,
                                   height + random.uniform(2.0, 5.0)));
  } else {
    const Eigen::Vector2d unit_offset(random.uniform(-0.3, 0.3) * size.x(),
                                      random.uniform(-0.3, 0.3) * size.y());
    shapes.push_back(boxShape(Eigen::Vector3d(centre.x() + unit_offset.x(),
                                              centre.y() + unit_offset.y(), ground + height + 1.0),
                              Eigen::Vector3d(4.0, 3.0, 2.0)));  // rooftop plant
  }
  world.addObject(ObjectKind::kBuilding, std::move(shapes));
}

void addBuildings(World& world, const YardGrid& grid, Random& random) {
  const WorldLayout& layout = world.layout;
  const double zone_start = grid.land_lane_y + layout.building_gap;
  const double zone_depth =
      layout.size_y - layout.fence_inset - kBuildingBackClearance - zone_start;
  const double x_end = grid.cross_lane_x.back();
  double x = grid.cross_lane_x.front() + random.uniform(0.0, 10.0);
  while (true) {
    const double width = random.uniform(25.0, 60.0);
    if (x + width > x_end) break;
    const double depth = random.uniform(15.0, std::max(15.0, std::min(40.0, zone_depth)));
    const double y = zone_start + random.uniform(0.0, std::max(0.0, zone_depth - depth));
    const bool workshop = random.chance(0.5);
    const double height = workshop ? random.uniform(8.0, 14.0) : random.uniform(6.0, 15.0);
    addBuilding(world, Eigen::Vector2d(x + 0.5 * width, y + 0.5 * depth),
                Eigen::Vector2d(width, depth), height, workshop, random);
    x += width + random.uniform(10.0, 25.0);
  }
}

void addFences(World& world) {
  const WorldLayout& layout = world.layout;
  const double lo = layout.fence_inset;
  const double hx = layout.size_x - layout.fence_inset;
  const double hy = layout.size_y - layout.fence_inset;
  const std::array<std::array<Eigen::Vector2d, 2>, 3> sides = {
      {{Eigen::Vector2d(lo, 0.0), Eigen::Vector2d(lo, hy)},
       {Eigen::Vector2d(lo, hy), Eigen::Vector2d(hx, hy)},
       {Eigen::Vector2d(hx, hy), Eigen::Vector2d(hx, 0.0)}}};
  for (const auto& side : sides) {
    world.addObject(ObjectKind::kFence,
                    segmentedLine(world.terrain, side[0], side[1], kFenceSegment, kFenceThickness,
                                  layout.fence_height, kFoundationDepth));
  }
}

}  // namespace

void addLandSide(World& world, const YardGrid& grid, Random& random) {
  addBuildings(world, grid, random);
  addFences(world);
}

}  // namespace duloc::sim::detail
