// Box models of quay cranes, gantry cranes, containers, IGVs and trucks in their object frames.
#include "duloc/sim/world/structure_shapes.hpp"

namespace duloc::sim {
namespace {

/// A box between two heights (bottom, top) with a footprint size and centre.
Shape upright(double x, double y, double size_x, double size_y, double bottom, double top) {
  return boxShape(Eigen::Vector3d(x, y, 0.5 * (bottom + top)),
                  Eigen::Vector3d(size_x, size_y, top - bottom));
}

}  // namespace

std::vector<Shape> quayCraneShapes(const QuayCraneSpec& spec) {
  std::vector<Shape> shapes;
  const double half_gauge = 0.5 * spec.gauge;
  const double half_spacing = 0.5 * spec.leg_spacing;
  for (const double x : {-half_spacing, half_spacing}) {
    for (const double y : {-half_gauge, half_gauge}) {
      shapes.push_back(
          upright(x, y, spec.leg_size, spec.leg_size, -kFoundationDepth, spec.portal_height + 1.0));
      shapes.push_back(upright(x, y, 6.0, 1.6, -kFoundationDepth, 1.8));  // bogie
    }
    // Portal beam across the rails, high above the apron lanes.
    shapes.push_back(boxShape(Eigen::Vector3d(x, 0.0, spec.portal_height),
                              Eigen::Vector3d(spec.leg_size, spec.gauge + spec.leg_size, 2.5)));
  }
  for (const double y : {-half_gauge, half_gauge}) {
    shapes.push_back(boxShape(Eigen::Vector3d(0.0, y, spec.sill_height),
                              Eigen::Vector3d(spec.leg_spacing + spec.leg_size, 1.6, 2.0)));
  }
  const double boom_length = spec.gauge + spec.outreach + spec.backreach;
  const double boom_y = 0.5 * (spec.backreach - spec.outreach);
  for (const double x : {-1.8, 1.8}) {
    shapes.push_back(boxShape(Eigen::Vector3d(x, boom_y, spec.boom_height),
                              Eigen::Vector3d(1.2, boom_length, 3.0)));
  }
  shapes.push_back(upright(0.0, -half_gauge, 6.0, 2.0, spec.boom_height + 1.5,
                           spec.boom_height + 15.0));  // apex
  shapes.push_back(upright(0.0, half_gauge + spec.backreach - 8.0, 8.0, 12.0,
                           spec.boom_height + 1.5,
                           spec.boom_height + 6.5));  // machinery house
  shapes.push_back(
      upright(0.0, -half_gauge - 10.0, 5.0, 6.0, spec.boom_height - 4.5, spec.boom_height - 1.5));
  return shapes;
}

std::vector<Shape> gantryCraneShapes(const GantryCraneSpec& spec) {
  std::vector<Shape> shapes;
  const double half_span = 0.5 * spec.span;
  const double half_base = 0.5 * spec.wheelbase;
  for (const double y : {-half_span, half_span}) {
    for (const double x : {-half_base, half_base}) {
      shapes.push_back(upright(x, y, spec.leg_size, spec.leg_size, 1.7, spec.girder_height));
      for (const double side : {-1.0, 1.0}) {  // tyre pairs at both ends of the sill beam
        shapes.push_back(upright(x + side * 0.8, y, 1.1, 0.7, -0.1, 1.1));
      }
    }
    shapes.push_back(upright(0.0, y, spec.wheelbase + 2.6, spec.leg_size, 0.5, 1.7));  // sill beam
    shapes.push_back(upright(0.0, y, spec.wheelbase + spec.leg_size, spec.leg_size,
                             spec.girder_height,
                             spec.girder_height + 1.2));  // top end beam
  }
  for (const double x : {-half_base, half_base}) {
    shapes.push_back(upright(x, 0.0, 1.0, spec.span + spec.leg_size, spec.girder_height + 1.2,
                             spec.girder_height + 3.0));  // main girder
  }
  shapes.push_back(
      upright(0.0, spec.trolley_y, 5.0, 4.0, spec.girder_height + 3.0, spec.girder_height + 5.5));
  shapes.push_back(
      upright(0.0, -half_span, 4.0, 1.5, spec.girder_height - 4.0, spec.girder_height - 1.5));
  return shapes;
}

std::vector<Shape> containerShapes(ContainerType type) {
  const Eigen::Vector3d size = containerSize(type);
  return {boxShape(Eigen::Vector3d(0.0, 0.0, 0.5 * size.z()), size)};
}

std::vector<Shape> igvShapes(const VehicleBody& body) {
  return {upright(0.0, 0.0, body.length, body.width, -body.lidar_height,
                  body.height - body.lidar_height)};
}

std::vector<Shape> truckShapes() {
  constexpr double kLength = 16.5;
  constexpr double kHalf = 0.5 * kLength;
  std::vector<Shape> shapes;
  shapes.push_back(upright(kHalf - 1.3, 0.0, 2.6, 2.5, 0.5, 3.5));      // cab
  shapes.push_back(upright(-0.1, 0.0, kLength - 0.2, 2.4, 0.9, 1.41));  // chassis and trailer bed
  for (const double x : {kHalf - 1.2, kHalf - 4.0, -kHalf + 1.0, -kHalf + 2.4, -kHalf + 3.8}) {
    shapes.push_back(upright(x, 0.0, 1.0, 2.5, 0.0, 1.0));  // axles
  }
  const Eigen::Vector3d box = containerSize(ContainerType::k40ft);
  shapes.push_back(upright(-kHalf + 0.3 + 0.5 * box.x(), 0.0, box.x(), box.y(),
                           kTruckHeight - box.z(), kTruckHeight));
  return shapes;
}

}  // namespace duloc::sim
