// The vehicle, port and survey realism sources act where they should and nowhere else: off, the
// scenario is the ideal one; the vehicle source moves only the fleet's bodies, the port source
// only the world, the survey source only adds the survey day's traffic.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "duloc/sim/scenario_setup.hpp"
#include "duloc/sim/world/world_json.hpp"

namespace duloc::sim {
namespace {

std::string worldText(const ScenarioSetup& setup) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("duloc_scenario_realism_" + std::to_string(::getpid()) + ".json"))
                               .string();
  writeWorldJson(setup.world, setup.changes ? &*setup.changes : nullptr, path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(path);
  return text.str();
}

double maxPoseDifference(const ScenarioSetup& a, const ScenarioSetup& b) {
  double worst = 0.0;
  for (std::size_t v = 0; v < a.fleet_trajectories.size(); ++v) {
    for (double t = 0.0; t <= a.duration_s; t += 0.05) {
      worst = std::max(worst, (a.fleet_trajectories[v].poseAt(t).matrix() -
                               b.fleet_trajectories[v].poseAt(t).matrix())
                                  .cwiseAbs()
                                  .maxCoeff());
    }
  }
  return worst;
}

SimConfig driveConfig(const RealismSources& realism) {
  SimConfig config;  // the yard world, seed 1
  config.vehicles = 2;
  config.duration_s = 40.0;
  config.changed_fraction = 0.2;
  config.realism = realism;
  config.out_dir =
      std::filesystem::temp_directory_path().string();  // validated, never written here
  return config;
}

TEST(ScenarioRealism, OtherSourcesLeaveTheIdealScenario) {
  // Every source but vehicle, port and survey on: those act on sensors, not on world and motion.
  RealismSources others = RealismSources::real();
  others.vehicle = others.port = others.survey = false;
  const ScenarioSetup ideal =
      buildScenario(driveConfig(RealismSources::ideal()), VehicleRig{}, Logger{});
  const ScenarioSetup rest = buildScenario(driveConfig(others), VehicleRig{}, Logger{});
  EXPECT_EQ(worldText(ideal), worldText(rest));
  EXPECT_EQ(maxPoseDifference(ideal, rest), 0.0);
  EXPECT_FALSE(ideal.body_motion.enabled);
}

TEST(ScenarioRealism, VehicleMovesTheBodiesAndPortAgesTheWorld) {
  RealismSources vehicle = RealismSources::ideal();
  vehicle.vehicle = true;
  RealismSources port = RealismSources::ideal();
  port.port = true;
  const ScenarioSetup ideal =
      buildScenario(driveConfig(RealismSources::ideal()), VehicleRig{}, Logger{});
  const ScenarioSetup moved = buildScenario(driveConfig(vehicle), VehicleRig{}, Logger{});
  const ScenarioSetup aged = buildScenario(driveConfig(port), VehicleRig{}, Logger{});
  EXPECT_EQ(worldText(ideal), worldText(moved));
  const double body = maxPoseDifference(ideal, moved);
  EXPECT_GT(body, 1e-3);  // suspension and road: mm to cm, mrad
  EXPECT_LT(body, 0.1);
  EXPECT_NE(worldText(ideal), worldText(aged));
  EXPECT_FALSE(aged.world.open_areas.empty());
  EXPECT_FALSE(aged.world.berths.empty());
}

TEST(ScenarioRealism, SurveyGetsTrafficOnlyWithTheSurveySource) {
  SimConfig config = driveConfig(RealismSources::ideal());
  config.day = SimDay::kSurvey;
  EXPECT_TRUE(buildScenario(config, VehicleRig{}, Logger{}).traffic.empty());
  config.realism.survey = true;
  EXPECT_FALSE(buildScenario(config, VehicleRig{}, Logger{}).traffic.empty());
  config.day = SimDay::kDrive;  // drives keep --dynamic as given
  EXPECT_TRUE(buildScenario(config, VehicleRig{}, Logger{}).traffic.empty());
}

}  // namespace
}  // namespace duloc::sim
