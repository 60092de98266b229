// Builds a simulated day from the run configuration.
#include "duloc/sim/scenario_setup.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "duloc/sim/motion/route.hpp"
#include "duloc/sim/motion/traffic.hpp"
#include "duloc/sim/world/structure_shapes.hpp"
#include "duloc/sim/world/world_generator.hpp"
#include "duloc/sim/world/world_layout.hpp"

namespace duloc::sim {
namespace {

/// Other IGVs and trucks of a survey day when --dynamic does not say: a working port does not stop
/// for its survey (a handful in the yard preset, a dozen on the port's 1.5 km).
constexpr int kSurveyTrafficYard = 4;
constexpr int kSurveyTrafficPort = 12;

int trafficCount(const SimConfig& config) {
  if (config.day == SimDay::kSurvey && config.realism.survey && config.dynamic_objects == 0) {
    return config.world == "port" ? kSurveyTrafficPort : kSurveyTrafficYard;
  }
  return config.dynamic_objects;
}

/// The fleet's suspension and the road it feels: the world's crane rails and a pavement field
/// seeded from the world seed (the same place gives the same bump on every day).
BodyMotionParams fleetBodyMotion(const World& world, const SimConfig& config) {
  BodyMotionParams motion;
  motion.enabled = config.realism.vehicle;
  if (!motion.enabled) return motion;
  constexpr double kTyreEnvelope = 0.3;  // a ~1 m tyre spreads a rail head over this much more [m]
  std::vector<RoadRail> rails;
  for (const RailLine& rail : world.rails)
    rails.push_back({rail.start, rail.end, rail.height, rail.width + kTyreEnvelope});
  PavementParams pavement;
  pavement.seed = config.seed * 0x9E3779B97F4A7C15ULL + 0x5A7E;
  motion.road = RoadSurface(std::move(rails), pavement);
  return motion;
}

std::vector<TrafficVehicle> makeTraffic(const World& world, const SimConfig& config,
                                        const std::vector<int>& fleet_nodes, std::uint32_t first_id,
                                        const Logger& logger) {
  std::vector<TrafficVehicle> traffic;
  const int count = trafficCount(config);
  if (count == 0) return traffic;
  const std::vector<TrafficActor> actors =
      planTraffic(world.lanes, world.terrain, count, config.duration_s,
                  config.effectiveDaySeed() + 17, TrafficParams{}, fleet_nodes, logger);
  VehicleBody
      traffic_body;  // the box frame is at mid-height, as igvShapes' frame is for 1.7 m / 0.85 m
  std::uint32_t id = first_id;
  for (const TrafficActor& actor : actors) {
    TrafficVehicle vehicle;
    vehicle.object_id = id++;
    vehicle.name = actor.name;
    if (actor.kind == ActorKind::kTruck) {
      vehicle.kind = ObjectKind::kTruck;
      // truckShapes() stand on the ground; the actor's frame is at mid-height of its box.
      vehicle.shapes_in_object =
          placeShapes(truckShapes(), Eigen::Vector3d(0.0, 0.0, -0.5 * actor.size.z()), 0.0);
    } else {
      vehicle.kind = ObjectKind::kIgv;
      traffic_body.height = actor.size.z();
      traffic_body.lidar_height = 0.5 * actor.size.z();
      vehicle.shapes_in_object = igvShapes(traffic_body);
    }
    const VehicleTrajectory trajectory = actor.trajectory;
    vehicle.T_map_object_at = [trajectory](double t_s) {
      return trajectory.poseAt(std::min(std::max(t_s, 0.0), trajectory.duration()));
    };
    traffic.push_back(std::move(vehicle));
  }
  return traffic;
}

/// The time each lane is first driven (its midpoint passed within half a lane width); negative for
/// lanes never driven. Sampled every 0.5 s, fine for lanes tens of metres long at <= 6 m/s.
std::vector<double> laneFirstDriven(const LaneGraph& lanes, const VehicleTrajectory& trajectory) {
  std::vector<double> first(lanes.edges.size(), -1.0);
  for (double t = 0.0; t <= trajectory.duration(); t += 0.5) {
    const Eigen::Vector2d p = trajectory.poseAt(t).translation().head<2>();
    for (std::size_t e = 0; e < lanes.edges.size(); ++e) {
      if (first[e] >= 0.0) continue;
      const auto [a, b] = lanes.edges[e];
      const Eigen::Vector2d mid = 0.5 * (lanes.nodes[static_cast<std::size_t>(a)] +
                                         lanes.nodes[static_cast<std::size_t>(b)]);
      if ((p - mid).norm() < 0.5 * lanes.lane_width) first[e] = t;
    }
  }
  return first;
}

void measureCoverage(ScenarioSetup& setup, bool trim_to_coverage, const Logger& logger) {
  std::vector<double> first(setup.world.lanes.edges.size(), -1.0);
  for (const VehicleTrajectory& trajectory : setup.fleet_trajectories) {
    const std::vector<double> mine = laneFirstDriven(setup.world.lanes, trajectory);
    for (std::size_t e = 0; e < first.size(); ++e) {
      if (mine[e] >= 0.0 && (first[e] < 0.0 || mine[e] < first[e])) first[e] = mine[e];
    }
  }
  const auto driven = static_cast<double>(
      std::count_if(first.begin(), first.end(), [](double t) { return t >= 0.0; }));
  setup.lane_coverage = first.empty() ? 0.0 : driven / static_cast<double>(first.size());
  if (!trim_to_coverage) return;
  if (setup.lane_coverage < 1.0) {
    logger.warn("survey covers {:.0f} % of the lanes in {:.0f} s; a longer --duration covers more",
                100.0 * setup.lane_coverage, setup.duration_s);
    return;
  }
  constexpr double kMarginS = 5.0;  // finish the last lane, not just its midpoint [s]
  const double done = *std::max_element(first.begin(), first.end()) + kMarginS;
  if (done < setup.duration_s) {
    logger.info("survey covers every lane by {:.0f} s; stopping there", done);
    setup.duration_s = done;
  }
}

}  // namespace

PortFeatures portFeatures(const RealismSources& realism) {
  PortFeatures features;
  features.open_areas = features.ships = realism.port;
  return features;
}

ScenarioSetup buildScenario(const SimConfig& config, const VehicleRig& rig, const Logger& logger) {
  config.validate();
  const WorldPreset preset = parsePreset(config.world);
  ScenarioSetup setup{generateWorld(preset, config.seed, portFeatures(config.realism)),
                      std::nullopt,
                      {},
                      {},
                      {},
                      {},
                      {}};
  const std::uint64_t day_seed = config.effectiveDaySeed();
  if (config.day == SimDay::kDrive) {
    AgeingMix mix;
    mix.enabled = config.realism.port;
    setup.changes = applyDayChanges(setup.world, config.changed_fraction, day_seed, mix);
    logger.info(
        "drive day: {} of {} container slots changed ({:.0f} %), {} objects flagged changed",
        setup.changes->slot_changes.size(), setup.world.slots.size(),
        100.0 * config.changed_fraction, setup.changes->changed_ids.size());
  }
  ActorParams actor_params;
  if (config.day == SimDay::kSurvey) actor_params.moving_crane_share = 0.0;  // a quiet survey day
  setup.actors = makeWorldActors(setup.world, actor_params, day_seed + 5);

  const int vehicles = config.day == SimDay::kSurvey ? 1 : config.vehicles;
  const std::vector<int> start_nodes = chooseStartNodes(setup.world.lanes, vehicles, day_seed + 11);
  std::uint32_t next_id = std::max(setup.actors.next_free_id, setup.world.next_object_id);
  RouteParams route;
  if (config.day == SimDay::kSurvey) {
    route.cover_lanes = true;       // drive every lane once before repeating any
    route.stop_probability = 0.05;  // a survey vehicle rarely waits
  }
  route.body_motion = fleetBodyMotion(setup.world, config);
  setup.body_motion = route.body_motion;
  for (int i = 0; i < vehicles; ++i) {
    setup.fleet_trajectories.push_back(
        planVehicleTrajectory(setup.world.lanes, setup.world.terrain, rig, MotionLimits{},
                              config.duration_s, day_seed + 101 * static_cast<std::uint64_t>(i + 1),
                              start_nodes[static_cast<std::size_t>(i)], route, logger));
    setup.fleet_object_ids.push_back(next_id++);
  }
  setup.duration_s = config.duration_s;
  measureCoverage(setup, config.day == SimDay::kSurvey, logger);
  setup.fleet_shapes = igvShapes(rig.body);
  setup.traffic = makeTraffic(setup.world, config, start_nodes, next_id, logger);
  logger.info(
      "world '{}' seed {}: {} objects, {} lanes, {} working cranes, {} traffic vehicles, {} fleet "
      "vehicles",
      config.world, config.seed, setup.world.objects.size(), setup.world.lanes.edges.size(),
      setup.actors.actors.size(), setup.traffic.size(), vehicles);
  return setup;
}

}  // namespace duloc::sim
