// world.json: the world module's description, extended with the day's moving objects.
#include "world_description.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "duloc/common/angles.hpp"
#include "duloc/common/atomic_file.hpp"
#include "duloc/sim/world/world_json.hpp"
#include "sensor_truth_json.hpp"

namespace duloc::sim {
namespace {

/// The drawn body-motion values (suspension, rail bumps, pavement): truth for scoring only.
nlohmann::json vehicleMotionJson(const BodyMotionParams& motion) {
  const SuspensionParams& s = motion.suspension;
  const PavementParams& p = motion.road.pavement();
  nlohmann::json rails = nlohmann::json::array();
  for (const RoadRail& rail : motion.road.rails()) {
    rails.push_back({{"start_m", {rail.start.x(), rail.start.y()}},
                     {"end_m", {rail.end.x(), rail.end.y()}},
                     {"height_m", rail.height},
                     {"bump_length_m", rail.bump_length}});
  }
  return {{"enabled", motion.enabled},
          {"suspension",
           {{"pitch_gain_deg_per_mps2", s.pitch_gain * kDegPerRad},
            {"roll_gain_deg_per_mps2", s.roll_gain * kDegPerRad},
            {"natural_frequency_hz", s.natural_frequency_hz},
            {"damping_ratio", s.damping_ratio}}},
          {"pavement",
           {{"seed", p.seed},
            {"rms_m", motion.enabled ? p.rms : 0.0},
            {"correlation_length_m", p.correlation_length},
            {"waves", p.waves}}},
          {"rail_bumps", rails}};
}

}  // namespace

void writeWorldDescription(const FleetSimulation& sim, const std::string& path) {
  const ScenarioSetup& setup = sim.setup();
  const SimConfig& config = sim.config();
  writeWorldJson(setup.world, setup.changes ? &*setup.changes : nullptr, path);
  nlohmann::json json;
  {
    std::ifstream in(path);
    json = nlohmann::json::parse(in);
  }
  json["day"] = config.day == SimDay::kSurvey ? "survey" : "drive";
  json["day_seed"] = config.effectiveDaySeed();
  nlohmann::json fleet = nlohmann::json::array();
  for (std::size_t i = 0; i < setup.fleet_object_ids.size(); ++i) {
    fleet.push_back(
        {{"vehicle", config.day == SimDay::kSurvey ? std::string("survey")
                                                   : vehicleId(static_cast<int>(i) + 1)},
         {"object_id", setup.fleet_object_ids[i]},
         {"static", false},
         {"sensors", sensorTruthJson(sim.sensorTruth(static_cast<int>(i)), sim.nominalRig(),
                                     config.realism)}});
  }
  json["fleet"] = fleet;
  nlohmann::json traffic = nlohmann::json::array();
  for (const TrafficVehicle& vehicle : setup.traffic) {
    traffic.push_back({{"name", vehicle.name},
                       {"object_id", vehicle.object_id},
                       {"kind", std::string(kindName(vehicle.kind))},
                       {"static", false}});
  }
  json["traffic"] = traffic;
  json["vehicle_motion"] = vehicleMotionJson(setup.body_motion);
  json["realism_sources"] = config.realism.names();
  nlohmann::json actors = nlohmann::json::array();
  for (const WorldActor& actor : setup.actors.actors) {
    actors.push_back({{"object_id", actor.object_id},
                      {"kind", std::string(kindName(actor.kind))},
                      {"static", false}});
  }
  json["working_cranes_and_loads"] = actors;
  json["replaced_static_ids"] = setup.actors.replaced_static_ids;
  files::writeFileAtomic(path, json.dump(1) + '\n');  // throws files::FileWriteError naming it
}

}  // namespace duloc::sim
