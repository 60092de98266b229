// FleetSimulation end to end on the yard world: sensor rates, faults, and vehicles seeing the
// moving things around them but never their own body.
#include <gtest/gtest.h>

#include <set>

#include "duloc/sim/fleet_simulation.hpp"
#include "duloc/sim/scenario_setup.hpp"

namespace duloc::sim {
namespace {

SimConfig yardDrive() {
  SimConfig config;
  config.world = "yard";
  config.seed = 11;
  config.vehicles = 2;
  config.duration_s = 6.0;
  config.dynamic_objects = 8;
  config.changed_fraction = 0.2;
  config.out_dir = "unused";
  return config;
}

struct Collected {
  std::vector<std::size_t> imu;
  std::vector<std::size_t> sweeps;
  std::vector<std::size_t> ground_truth;
  std::vector<std::set<std::uint32_t>> seen_ids;
  std::vector<std::size_t> points;
};

Collected runAll(FleetSimulation& sim) {
  const int n = sim.vehicleCount();
  Collected c{std::vector<std::size_t>(static_cast<std::size_t>(n)),
              std::vector<std::size_t>(static_cast<std::size_t>(n)),
              std::vector<std::size_t>(static_cast<std::size_t>(n)),
              std::vector<std::set<std::uint32_t>>(static_cast<std::size_t>(n)),
              {}};
  std::vector<int> all;
  for (int v = 0; v < n; ++v) all.push_back(v);
  do {
    const auto periods = sim.simulatePeriod(all);
    for (std::size_t v = 0; v < periods.size(); ++v) {
      c.imu[v] += periods[v].imu.size();
      c.ground_truth[v] += periods[v].ground_truth.size();
      if (periods[v].head_sweeps.empty()) continue;
      ++c.sweeps[v];
      EXPECT_EQ(periods[v].head_arrival.size(), periods[v].head_sweeps.size());
      std::size_t points = 0;
      for (std::size_t h = 0; h < periods[v].head_sweeps.size(); ++h) {
        const LidarSweep& sweep = periods[v].head_sweeps[h];
        points += sweep.points.size();
        EXPECT_EQ(sweep.object_ids.size(), sweep.points.size());
        EXPECT_GT(periods[v].head_arrival[h], sweep.stamp)
            << "a sweep arrives after its first point";
        c.seen_ids[v].insert(sweep.object_ids.begin(), sweep.object_ids.end());
      }
      c.points.push_back(points);
    }
  } while (sim.advance());
  return c;
}

TEST(FleetSimulation, RatesMatchTheSensors) {
  FleetSimulation sim(yardDrive(), VehicleRig{});
  ASSERT_EQ(sim.vehicleCount(), 2);
  EXPECT_EQ(sim.periodCount(), 60);
  const Collected c = runAll(sim);
  for (int v = 0; v < 2; ++v) {
    EXPECT_EQ(c.sweeps[static_cast<std::size_t>(v)], 60u);
    EXPECT_NEAR(static_cast<double>(c.imu[static_cast<std::size_t>(v)]), 600.0, 1.0);
    EXPECT_EQ(c.ground_truth[static_cast<std::size_t>(v)], 300u);
  }
  for (std::size_t points : c.points) {
    EXPECT_GT(points, 12000u);
    EXPECT_LT(points, 50000u);
  }
}

TEST(FleetSimulation, FaultsRemoveSamplesAndSweeps) {
  SimConfig config = yardDrive();
  config.vehicles = 1;
  config.faults.imu_dropouts.push_back({2.0, 1.0});
  config.faults.lidar_dropouts.push_back({4.0, 0.5});
  config.faults.dead_lidar_head = 1;
  FleetSimulation sim(config, VehicleRig{});
  const Collected c = runAll(sim);
  EXPECT_NEAR(static_cast<double>(c.imu[0]), 500.0, 1.0);         // 100 samples lost in [2, 3) s
  EXPECT_EQ(c.sweeps[0], 55u);                                    // 5 sweeps lost in [4, 4.5) s
  for (std::size_t points : c.points) EXPECT_LT(points, 30000u);  // one head only
}

TEST(FleetSimulation, VehicleFaultsHitOnlyTheirVehicle) {
  SimConfig config = yardDrive();
  config.vehicle_faults.push_back(parseVehicleFault("IGV02:imu-dropout:1:2"));
  config.vehicle_faults.push_back(parseVehicleFault("IGV01:lidar-dropout:3:1"));
  FleetSimulation sim(config, VehicleRig{});
  const Collected c = runAll(sim);
  EXPECT_NEAR(static_cast<double>(c.imu[0]), 600.0, 1.0);
  EXPECT_NEAR(static_cast<double>(c.imu[1]), 400.0, 1.0);  // 200 samples lost in [1, 3) s
  EXPECT_EQ(c.sweeps[0], 50u);                             // 10 sweeps lost in [3, 4) s
  EXPECT_EQ(c.sweeps[1], 60u);
}

TEST(VehicleFault, ParsesAndRejectsClearly) {
  const VehicleFault fault = parseVehicleFault("IGV07:lidar-dropout:12.5:3");
  EXPECT_EQ(fault.vehicle, 6);
  EXPECT_FALSE(fault.imu);
  EXPECT_DOUBLE_EQ(fault.window.start_s, 12.5);
  EXPECT_DOUBLE_EQ(fault.window.duration_s, 3.0);
  for (const char* bad : {"IGV7:imu-dropout:1:2", "IGV00:imu-dropout:1:2", "IGV01:gps-dropout:1:2",
                          "IGV01:imu-dropout:1", "IGV01:imu-dropout:-1:2", "imu-dropout:1:2"}) {
    EXPECT_THROW(parseVehicleFault(bad), std::invalid_argument) << bad;
  }
  SimConfig config = yardDrive();
  config.vehicle_faults.push_back(parseVehicleFault("IGV03:imu-dropout:1:2"));  // the fleet has 2
  EXPECT_THROW(config.validate(), std::invalid_argument);
}

TEST(FleetSimulation, VehiclesSeeMovingThingsButNotThemselves) {
  FleetSimulation sim(yardDrive(), VehicleRig{});
  const ScenarioSetup& setup = sim.setup();
  std::set<std::uint32_t> moving;
  for (const TrafficVehicle& vehicle : setup.traffic) moving.insert(vehicle.object_id);
  for (std::uint32_t id : setup.fleet_object_ids) moving.insert(id);
  const Collected c = runAll(sim);
  std::size_t moving_seen = 0;
  for (std::size_t v = 0; v < c.seen_ids.size(); ++v) {
    EXPECT_EQ(c.seen_ids[v].count(setup.fleet_object_ids[v]), 0u)
        << "vehicle " << v << " saw its own body";
    for (std::uint32_t id : c.seen_ids[v]) moving_seen += moving.count(id);
  }
  EXPECT_GT(moving_seen, 0u) << "no vehicle saw any traffic or fleet vehicle";
}

TEST(FleetSimulation, SameSeedSameData) {
  SimConfig config = yardDrive();
  config.vehicles = 1;
  config.duration_s = 1.0;
  FleetSimulation a(config, VehicleRig{});
  FleetSimulation b(config, VehicleRig{});
  const auto pa = a.simulatePeriod({0});
  const auto pb = b.simulatePeriod({0});
  ASSERT_EQ(pa[0].head_sweeps.size(), 2U);
  ASSERT_EQ(pb[0].head_sweeps.size(), 2U);
  for (std::size_t h = 0; h < 2; ++h) {
    const LidarSweep& sa = pa[0].head_sweeps[h];
    const LidarSweep& sb = pb[0].head_sweeps[h];
    EXPECT_EQ(sa.frame_id, sb.frame_id);
    ASSERT_EQ(sa.points.size(), sb.points.size());
    for (std::size_t i = 0; i < sa.points.size(); ++i) {
      ASSERT_EQ(sa.points[i].x, sb.points[i].x);
      ASSERT_EQ(sa.points[i].time, sb.points[i].time);
    }
  }
  ASSERT_EQ(pa[0].imu.size(), pb[0].imu.size());
  EXPECT_EQ(pa[0].imu.back().linear_acceleration, pb[0].imu.back().linear_acceleration);
  config.day_seed = 999;
  FleetSimulation c(config, VehicleRig{});
  EXPECT_NE(c.simulatePeriod({0})[0].imu.back().linear_acceleration,
            pa[0].imu.back().linear_acceleration);
}

}  // namespace
}  // namespace duloc::sim
