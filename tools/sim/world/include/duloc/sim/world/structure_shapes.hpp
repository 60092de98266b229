// Shapes of the port's machines and vehicles in their own object frames, shared by the static
// world (placed once per day) and by the instanced prototypes of moving things.
#pragma once

#include <vector>

#include "duloc/sim/vehicle_rig.hpp"
#include "duloc/sim/world/world_objects.hpp"

namespace duloc::sim {

/// Ship-to-shore crane. Frame: ground at the middle of the gauge, x along the rails, y inland.
struct QuayCraneSpec {
  double gauge = 30.0;          ///< rail to rail [m]
  double leg_spacing = 18.0;    ///< leg centres along the rail [m]
  double leg_size = 2.0;        ///< leg cross-section [m]
  double sill_height = 12.0;    ///< sill beams joining the legs on one rail [m]
  double portal_height = 42.0;  ///< portal beams across the rails [m]
  double boom_height = 46.0;    ///< boom and girder [m]
  double outreach = 50.0;       ///< boom beyond the seaside rail [m]
  double backreach = 20.0;      ///< girder beyond the landside rail [m]
};

/// Rubber-tyred gantry crane. Frame: ground at the middle of its span, x along travel, y across.
struct GantryCraneSpec {
  double span = 23.0;           ///< leg centres across the block [m]
  double wheelbase = 7.0;       ///< leg centres along the block [m]
  double leg_size = 1.2;        ///< [m]
  double girder_height = 19.5;  ///< top girders [m]
  double trolley_y = 8.8;       ///< trolley position across, from the span middle [m]
};

/// Extra depth every structure reaches below its ground point, so it meets a sloped ground.
inline constexpr double kFoundationDepth = 0.5;  ///< [m]
/// Height of truckShapes(): the top of the container it carries.
inline constexpr double kTruckHeight = 4.0;  ///< [m]

std::vector<Shape> quayCraneShapes(const QuayCraneSpec& spec);
std::vector<Shape> gantryCraneShapes(const GantryCraneSpec& spec);
/// One container, origin at the middle of its bottom face.
std::vector<Shape> containerShapes(ContainerType type);
/// The IGV body box in the body (`lidar`) frame: centred, z from -lidar_height to height -
/// lidar_height.
std::vector<Shape> igvShapes(const VehicleBody& body);
/// A 16.5 m x 2.5 m x 4 m tractor, trailer and 40 ft container. Origin on the ground under the
/// footprint centre, x forward (registerStandardPrototypes lifts it to the box centre).
std::vector<Shape> truckShapes();

}  // namespace duloc::sim
