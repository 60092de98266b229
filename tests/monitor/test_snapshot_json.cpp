// The dashboard feed's JSON: keys with units, vehicles with state and alerts, alert times, tiles.
#include <gtest/gtest.h>

#include "duloc/monitor/fleet_model.hpp"
#include "duloc/monitor/snapshot_json.hpp"
#include "monitor_test_support.hpp"

namespace duloc::monitor {
namespace {

using testing::healthyHealth;
using testing::healthyPose;
using testing::ManualClock;
using testing::tileAt;

TEST(SnapshotJson, CarriesVehiclesAlertsAndTilesWithUnits) {
  ManualClock clock;
  FleetModel model;
  MapTiles manifest;
  manifest.map_id = "yard";
  manifest.manifest_version = 7;
  manifest.tile_size_m = 50.0;
  manifest.tiles = {tileAt(0, 0), tileAt(1, 0, 50.0, 3)};
  model.onManifest(manifest, clock.now_ns);
  auto pose = healthyPose("IGV07", 1, 20.0, 30.0, 3.0);
  pose.q_map_imu = {0.0, 0.0, std::sin(0.25), std::cos(0.25)};  // yaw 0.5 rad
  model.onPose(pose, clock.advance(0.05));
  model.onPose(healthyPose("IGV08", 1, 60.0, 10.0), clock.now_ns);
  model.onHealth(healthyHealth("IGV07", 1), clock.now_ns);
  model.tick(clock.advance(3.5));  // both offline (both silent: past after_s + fleet_hold_s)
  model.onPose(healthyPose("IGV08", 2, 60.0, 10.0), clock.advance(0.1));  // IGV08 back

  const auto s = model.snapshot(clock.now_ns);
  const auto fleet = fleetJson(s);
  EXPECT_EQ(fleet["vehicle_count"], 2);
  EXPECT_EQ(fleet["vehicles_online"], 1);
  const auto& v7 = fleet["vehicles"][0];
  EXPECT_EQ(v7["vehicle_id"], "IGV07");
  EXPECT_EQ(v7["state"], "TRACKING");
  EXPECT_FALSE(v7["online"].get<bool>());
  EXPECT_NEAR(v7["yaw_rad"].get<double>(), 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(v7["x_m"].get<double>(), 20.0);
  EXPECT_EQ(v7["alerts"], nlohmann::json::array({"OFFLINE"}));
  EXPECT_DOUBLE_EQ(v7["health"]["imu_rate_hz"].get<double>(), 100.0);
  EXPECT_EQ(v7["history"]["map_check_offset_m"].size(), 1u);
  EXPECT_TRUE(fleet["vehicles"][1]["health"].is_null());

  const auto alerts = alertsJson(s);
  ASSERT_EQ(alerts["active"].size(), 1u);
  EXPECT_EQ(alerts["active"][0]["alert_id"], "OFFLINE/IGV07");
  EXPECT_EQ(alerts["active"][0]["raised_ms"], (1000 * kNsPerSecond + fromSeconds(3.55)) / 1000000);
  ASSERT_EQ(alerts["recent_cleared"].size(), 1u);
  EXPECT_EQ(alerts["recent_cleared"][0]["alert_id"], "OFFLINE/IGV08");
  EXPECT_GT(alerts["recent_cleared"][0]["cleared_ms"], alerts["recent_cleared"][0]["raised_ms"]);

  const auto tiles = tilesJson(s);
  EXPECT_EQ(tiles["map_id"], "yard");
  EXPECT_EQ(tiles["manifest_version"], 7);
  ASSERT_EQ(tiles["tiles"].size(), 2u);
  EXPECT_EQ(tiles["tiles"][1]["version"], 3);
  EXPECT_DOUBLE_EQ(tiles["tiles"][1]["max_x_m"].get<double>(), 100.0);
  EXPECT_FALSE(tiles["tiles"][1]["stale"].get<bool>());
  const auto stream = streamJson(s);
  EXPECT_EQ(stream["fleet"], fleet);
}

TEST(SnapshotJson, LongHealthHistoriesAreThinnedKeepingTheNewestPoint) {
  FleetSnapshot s;
  VehicleView v;
  v.vehicle_id = "IGV01";
  for (int i = 0; i < 300; ++i) {
    v.history.push_back({static_cast<StampNs>(i) * kNsPerSecond, 0.01 * i, 0.5});
  }
  s.vehicles.push_back(v);
  const auto history = fleetJson(s)["vehicles"][0]["history"];
  EXPECT_LE(history["t_ms"].size(), 120u);
  EXPECT_GE(history["t_ms"].size(), 100u);
  EXPECT_EQ(history["t_ms"].back(), 299000);
  EXPECT_DOUBLE_EQ(history["map_check_offset_m"].back().get<double>(), 2.99);
}

}  // namespace
}  // namespace duloc::monitor
