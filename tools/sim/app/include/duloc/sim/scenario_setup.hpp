// Everything a simulated day is made of before the first sweep: the world of the day (with its
// changes since the survey), the moving cranes and hoisted containers, the traffic, and each fleet
// vehicle's trajectory. Deterministic: the world from --seed, the day from its day seed.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "duloc/common/logger.hpp"
#include "duloc/sim/motion/vehicle_trajectory.hpp"
#include "duloc/sim/sim_config.hpp"
#include "duloc/sim/vehicle_rig.hpp"
#include "duloc/sim/world/day_changes.hpp"
#include "duloc/sim/world/world.hpp"
#include "duloc/sim/world/world_actors.hpp"
#include "duloc/sim/world/world_generator.hpp"

namespace duloc::sim {

/// Another vehicle on the lanes, as the scene needs it.
struct TrafficVehicle {
  std::uint32_t object_id = 0;
  ObjectKind kind = ObjectKind::kTruck;
  std::string name;  ///< "igv03", "truck01"
  std::vector<Shape> shapes_in_object;
  std::function<Eigen::Isometry3d(double t_s)> T_map_object_at;
};

struct ScenarioSetup {
  World world;
  std::optional<DayChanges> changes;  ///< drive days only
  WorldActors actors;                 ///< working cranes and the containers they move
  std::vector<TrafficVehicle> traffic;
  std::vector<VehicleTrajectory> fleet_trajectories;  ///< T_map_body of IGV01.. (body = lidar)
  std::vector<std::uint32_t> fleet_object_ids;
  std::vector<Shape> fleet_shapes;  ///< the IGV body in its `lidar` frame
  BodyMotionParams body_motion{};   ///< the fleet's suspension and road (off in the ideal world)
  /// Simulated length [s]: the configured duration, or on the survey day the time by which every
  /// lane has been driven (plus a margin) when that comes first.
  double duration_s = 0.0;
  double lane_coverage = 0.0;  ///< share of lanes the fleet drives within duration_s
};

/// The port features of the static world that the realism asks for (open aprons, ships with
/// `port`): the survey-day world any tool rebuilds from a seed.
PortFeatures portFeatures(const RealismSources& realism);

/// Throws std::invalid_argument when the world cannot hold the requested fleet and traffic.
ScenarioSetup buildScenario(const SimConfig& config, const VehicleRig& rig, const Logger& logger);

}  // namespace duloc::sim
