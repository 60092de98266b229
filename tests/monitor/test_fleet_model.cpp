// The FleetModel wired: alerts from the reports of several vehicles, their DDS liveliness, vehicles
// that come and go, duplicate ids, malformed reports (counted with their reason, never reaching the
// rules), the manifest's coverage and versions.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "duloc/monitor/fleet_model.hpp"
#include "monitor_test_support.hpp"

namespace duloc::monitor {
namespace {

using testing::healthyHealth;
using testing::healthyPose;
using testing::ManualClock;
using testing::tileAt;

bool has(const std::vector<Alert>& alerts, const std::string& id, bool active) {
  for (const auto& a : alerts) {
    if (a.alert_id == id && a.active == active) return true;
  }
  return false;
}

class FleetModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    MapTiles manifest;
    manifest.map_id = "port";
    manifest.manifest_version = 3;
    manifest.tile_size_m = 50.0;
    for (int ix = 0; ix < 4; ++ix) manifest.tiles.push_back(tileAt(ix, 0));
    model_.onManifest(manifest, clock_.now_ns);
  }

  /// `seconds` of 20 Hz poses (and 1 Hz health) from each vehicle in `ids`; returns the alerts.
  std::vector<Alert> drive(const std::vector<std::string>& ids, double seconds,
                           double offset_m = 0.03) {
    std::vector<Alert> all;
    const int steps = static_cast<int>(std::lround(seconds * 20));
    for (int i = 0; i < steps; ++i) {
      clock_.advance(0.05);
      stamp_ += kNsPerSecond / 20;
      for (std::size_t v = 0; v < ids.size(); ++v) {
        auto pose =
            healthyPose(ids[v], stamp_, 10.0 + 0.1 * i, 10.0 + 5.0 * static_cast<double>(v), 2.0);
        pose.endpoint = endpointOf(ids[v]);
        auto got = model_.onPose(pose, clock_.now_ns);
        all.insert(all.end(), got.begin(), got.end());
        if (i % 20 == 0) {
          auto h = healthyHealth(ids[v], stamp_);
          h.endpoint = endpointOf(ids[v]) + 1;
          h.map_check_offset_m = offset_m;
          got = model_.onHealth(h, clock_.now_ns);
          all.insert(all.end(), got.begin(), got.end());
        }
      }
      auto got = model_.tick(clock_.now_ns);
      all.insert(all.end(), got.begin(), got.end());
    }
    return all;
  }

  /// The DDS writer of a vehicle's poses (its health writer: the next id).
  static std::uint64_t endpointOf(const std::string& id) {
    return 1000 + 2 * std::hash<std::string>{}(id) % 1000;
  }

  VehicleView view(const std::string& id) const {
    for (const auto& v : model_.snapshot(clock_.now_ns).vehicles) {
      if (v.vehicle_id == id) return v;
    }
    ADD_FAILURE() << id << " not in the snapshot";
    return {};
  }

  ManualClock clock_;
  StampNs stamp_ = 0;
  FleetModel model_;
};

TEST_F(FleetModelTest, AHealthyFleetRaisesNothing) {
  const auto alerts = drive({"IGV01", "IGV02", "IGV03"}, 30.0);
  EXPECT_TRUE(alerts.empty()) << alerts.front().alert_id << ": " << alerts.front().message;
  const auto s = model_.snapshot(clock_.now_ns);
  ASSERT_EQ(s.vehicles.size(), 3u);
  EXPECT_EQ(s.vehiclesOnline(), 3u);
  EXPECT_EQ(s.vehicles[0].state, VehicleState::kTracking);
  EXPECT_EQ(s.vehicles[0].history.size(), 30u);
  EXPECT_EQ(s.tiles.size(), 4u);
  EXPECT_EQ(s.manifest_version, 3u);
}

TEST_F(FleetModelTest, AVehicleThatStopsIsOfflineWithinTwoSecondsAndBackWhenItReturns) {
  drive({"IGV01", "IGV02"}, 3.0);
  const StampNs stopped = clock_.now_ns;
  std::vector<Alert> alerts;
  StampNs raised = 0;
  for (int i = 0; i < 40 && raised == 0; ++i) {
    alerts = drive({"IGV01"}, 0.05);
    if (has(alerts, "OFFLINE/IGV02", true)) raised = clock_.now_ns;
  }
  ASSERT_NE(raised, 0);
  EXPECT_LE(toSeconds(raised - stopped), 2.0);
  EXPECT_EQ(model_.snapshot(clock_.now_ns).vehiclesOnline(), 1u);
  alerts = drive({"IGV01", "IGV02"}, 0.1);
  EXPECT_TRUE(has(alerts, "OFFLINE/IGV02", false));
  EXPECT_EQ(model_.alerts().recentCleared().front().alert_id, "OFFLINE/IGV02");
}

TEST_F(FleetModelTest, AMonitorThatDidNotRunRaisesNoOfflineUntilTheQueuedSamplesArrive) {
  drive({"IGV01", "IGV02"}, 3.0);
  // The monitor's own process got no CPU for 1.6 s: its first tick after it sees every vehicle
  // silent although their samples are only queued.
  clock_.advance(1.6);
  EXPECT_FALSE(has(model_.tick(clock_.now_ns), "OFFLINE/IGV01", true));
  EXPECT_EQ(model_.counters().stalls, 1u);
  // The samples arrive: nothing was raised, and both vehicles stay online.
  for (const auto& a : drive({"IGV01", "IGV02"}, 2.0))
    EXPECT_NE(a.kind, AlertKind::kOffline) << a.alert_id;
  // A vehicle that really stopped during the stall is still flagged, after the held second.
  clock_.advance(1.6);
  model_.tick(clock_.now_ns);
  StampNs raised = 0;
  const StampNs resumed = clock_.now_ns;
  for (int i = 0; i < 60 && raised == 0; ++i) {
    if (has(drive({"IGV01"}, 0.05), "OFFLINE/IGV02", true)) raised = clock_.now_ns;
  }
  ASSERT_NE(raised, 0);
  EXPECT_LE(toSeconds(raised - resumed), 1.2);
}

TEST_F(FleetModelTest, ClocksOffsetBetweenVehiclesAreNoSilenceAndHideNone) {
  // IGV01's clock leads IGV02's by 2 s (it started 2 s earlier: a staggered replay).
  const auto step = [&](bool igv01, bool igv02) {
    clock_.advance(0.05);
    stamp_ += kNsPerSecond / 20;
    std::vector<Alert> out;
    if (igv01)
      out = model_.onPose(healthyPose("IGV01", stamp_ + 2 * kNsPerSecond, 10, 10), clock_.now_ns);
    if (igv02) {
      const auto got = model_.onPose(healthyPose("IGV02", stamp_, 10, 20), clock_.now_ns);
      out.insert(out.end(), got.begin(), got.end());
    }
    const auto got = model_.tick(clock_.now_ns);
    out.insert(out.end(), got.begin(), got.end());
    return out;
  };
  for (int i = 0; i < 60; ++i) step(true, true);
  // Both late for 1.5 s (their host, not the monitor): the 2 s offset is not taken for silence.
  for (int i = 0; i < 30; ++i) EXPECT_TRUE(step(false, false).empty());
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(step(true, true).empty());
  // The leader falls silent: flagged once the other's own stamps moved 1 s, not after it caught
  // up with the leader's.
  StampNs raised = 0;
  const StampNs stopped = clock_.now_ns;
  for (int i = 0; i < 60 && raised == 0; ++i) {
    if (has(step(false, true), "OFFLINE/IGV01", true)) raised = clock_.now_ns;
  }
  ASSERT_NE(raised, 0);
  EXPECT_LE(toSeconds(raised - stopped), 1.1);
}

TEST_F(FleetModelTest, AVehicleWhoseWriterIsAliveStaysOnlineThroughAStallOfItsEstimator) {
  // Its health writer's liveliness comes before its first sample (at match).
  model_.onLiveliness({endpointOf("IGV02") + 1, true}, clock_.now_ns);
  drive({"IGV01", "IGV02"}, 3.0);
  EXPECT_EQ(view("IGV02").liveliness, WriterLiveliness::kAlive);
  EXPECT_EQ(view("IGV01").liveliness, WriterLiveliness::kUnknown);
  // IGV02's estimator gets no CPU for 4 s while IGV01 drives on; its heartbeat keeps the writer
  // alive.
  for (const auto& a : drive({"IGV01"}, 4.0)) EXPECT_NE(a.alert_id, "OFFLINE/IGV02") << a.message;
  EXPECT_TRUE(view("IGV02").online);
  // Then its process dies: the lease runs out and the next tick raises OFFLINE.
  model_.onLiveliness({endpointOf("IGV02") + 1, false}, clock_.now_ns);
  EXPECT_EQ(view("IGV02").liveliness, WriterLiveliness::kLost);
  const auto alerts = drive({"IGV01"}, 0.05);
  ASSERT_TRUE(has(alerts, "OFFLINE/IGV02", true));
  EXPECT_NE(alerts.front().message.find("DDS liveliness lost"), std::string::npos);
}

TEST_F(FleetModelTest, AnAliveVehicleThatDoesNotPublishIsOfflineAfterTheAliveHold) {
  model_.onLiveliness({endpointOf("IGV02"), true}, clock_.now_ns);
  drive({"IGV01", "IGV02"}, 2.0);
  StampNs raised = 0;
  const StampNs stopped = clock_.now_ns;
  for (int i = 0; i < 200 && raised == 0; ++i) {
    if (has(drive({"IGV01"}, 0.05), "OFFLINE/IGV02", true)) raised = clock_.now_ns;
  }
  ASSERT_NE(raised, 0);
  EXPECT_NEAR(toSeconds(raised - stopped), 5.05, 0.051);  // alive_hold_s, at the 20 Hz tick
}

TEST_F(FleetModelTest, TheLivelinessOfAWriterNoVehicleUsesKeepsNoneOnline) {
  drive({"IGV01", "IGV02"}, 2.0);
  model_.onLiveliness({777, true}, clock_.now_ns);  // a writer that sent nothing accepted
  EXPECT_TRUE(has(drive({"IGV01"}, 1.2), "OFFLINE/IGV02", true));
  EXPECT_EQ(view("IGV02").liveliness, WriterLiveliness::kUnknown);
}

TEST_F(FleetModelTest, DriftIsRaisedForTheDriftingVehicleOnly) {
  drive({"IGV01", "IGV02"}, 2.0);
  std::vector<Alert> alerts;
  for (int i = 0; i < 3; ++i) {
    const auto got = drive({"IGV01"}, 1.0, 0.5);
    alerts.insert(alerts.end(), got.begin(), got.end());
    drive({"IGV02"}, 0.0);
  }
  EXPECT_TRUE(has(alerts, "DRIFT/IGV01", true));
  EXPECT_FALSE(has(alerts, "DRIFT/IGV02", true));
  const auto s = model_.snapshot(clock_.now_ns);
  ASSERT_EQ(s.vehicles[0].alerts.size(), 1u);
  EXPECT_EQ(s.vehicles[0].alerts[0], AlertKind::kDrift);
}

TEST_F(FleetModelTest, MalformedReportsAreCountedWithTheirReasonAndDropped) {
  auto nan_pose = healthyPose("IGV01", 1, std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_TRUE(model_.onPose(nan_pose, clock_.now_ns).empty());
  EXPECT_TRUE(model_.onPose(healthyPose("", 1, 0.0, 0.0), clock_.now_ns).empty());
  auto bad_state = healthyPose("IGV01", 1, 0.0, 0.0);
  bad_state.state = 42;
  EXPECT_TRUE(model_.onPose(bad_state, clock_.now_ns).empty());
  auto bad_id = healthyHealth("IGV\x01", 1);
  EXPECT_TRUE(model_.onHealth(bad_id, clock_.now_ns).empty());
  auto bad_rate = healthyHealth("IGV01", 1);
  bad_rate.imu_rate_hz = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(model_.onHealth(bad_rate, clock_.now_ns).empty());

  const auto& c = model_.counters();
  EXPECT_EQ(c.malformed, 5u);
  EXPECT_EQ(c.malformed_by_reason.at("position not finite"), 1u);
  EXPECT_EQ(c.malformed_by_reason.at("empty vehicle id"), 1u);
  EXPECT_EQ(c.malformed_by_reason.at("unknown state 42"), 1u);
  EXPECT_EQ(c.malformed_by_reason.at("vehicle id with non-printable characters"), 1u);
  EXPECT_EQ(c.malformed_by_reason.at("health metric not finite"), 1u);
  EXPECT_TRUE(model_.snapshot(clock_.now_ns).vehicles.empty());  // none reached a track
}

TEST_F(FleetModelTest, NonConformingButPrintableIdsAreAcceptedAndCounted) {
  model_.onPose(healthyPose("truck-7", 1, 10.0, 10.0), clock_.now_ns);
  EXPECT_EQ(model_.counters().nonconforming_ids, 1u);
  EXPECT_EQ(model_.snapshot(clock_.now_ns).vehicles.at(0).vehicle_id, "truck-7");
}

TEST_F(FleetModelTest, ASecondWriterOfTheSameIdIsCountedNotMixedIn) {
  drive({"IGV05"}, 1.0);
  auto impostor = healthyPose("IGV05", stamp_ + 1, 180.0, 40.0);
  impostor.writer = 2;
  EXPECT_TRUE(model_.onPose(impostor, clock_.now_ns).empty());
  EXPECT_TRUE(model_.onPose(impostor, clock_.now_ns).empty());
  const auto s = model_.snapshot(clock_.now_ns);
  EXPECT_EQ(s.counters.duplicate_samples, 2u);
  EXPECT_EQ(s.vehicles.at(0).duplicate_samples, 2u);
  EXPECT_LT(s.vehicles.at(0).x_m, 100.0);  // still the first writer's pose
  // Once the first writer is silent (the monitor ticking at 20 Hz meanwhile; the only vehicle, so
  // OFFLINE waits the fleet hold too), the second takes over.
  for (int i = 0; i < 70; ++i) {
    clock_.advance(0.05);
    model_.tick(clock_.now_ns);
  }
  EXPECT_TRUE(has(model_.onPose(impostor, clock_.now_ns), "OFFLINE/IGV05", false));
  EXPECT_NEAR(model_.snapshot(clock_.now_ns).vehicles.at(0).x_m, 180.0, 1e-9);
}

TEST_F(FleetModelTest, VehiclesThatComeAndGoAreForgottenAfterALongSilence) {
  drive({"IGV01", "IGV02"}, 1.0);
  drive({"IGV01"}, 3.0);
  ASSERT_TRUE(model_.alerts().isActive("OFFLINE/IGV02"));
  clock_.advance(3600.5);  // both silent past forget_after_s
  const auto alerts = model_.tick(clock_.now_ns);
  EXPECT_TRUE(has(alerts, "OFFLINE/IGV02", false));
  EXPECT_TRUE(model_.snapshot(clock_.now_ns).vehicles.empty());
  drive({"IGV02"}, 1.0);  // and may come back
  EXPECT_EQ(model_.snapshot(clock_.now_ns).vehicles.size(), 1u);
}

TEST_F(FleetModelTest, OutOfMapUsesTheManifestsCoverage) {
  drive({"IGV01"}, 1.0);
  std::vector<Alert> alerts;
  for (int i = 0; i < 20; ++i) {
    clock_.advance(0.05);
    stamp_ += kNsPerSecond / 20;
    auto got = model_.onPose(healthyPose("IGV01", stamp_, 250.0, 25.0), clock_.now_ns);
    alerts.insert(alerts.end(), got.begin(), got.end());
  }
  EXPECT_TRUE(has(alerts, "OUT_OF_MAP/IGV01", true));
  EXPECT_TRUE(has(alerts, "DRIFT/IGV01", true));  // it also jumped 240 m in 50 ms
}

TEST_F(FleetModelTest, StaleTileFromTwoVehiclesAndANewVersionClearsIt) {
  std::vector<Alert> alerts;
  for (const char* id : {"IGV01", "IGV02"}) {
    auto h = healthyHealth(id, 1);
    h.change_evidence = {{"t_+0002_+0000", 2000, 150, 10.0, {{2, 3, 200, 150}}}};
    auto got = model_.onHealth(h, clock_.advance(1.0));
    alerts.insert(alerts.end(), got.begin(), got.end());
  }
  ASSERT_TRUE(has(alerts, "MAP_STALE/t_+0002_+0000", true));
  auto s = model_.snapshot(clock_.now_ns);
  EXPECT_TRUE(s.tiles.at(2).stale);
  EXPECT_EQ(s.tiles.at(2).vehicles_reporting, 2);
  MapTiles next;
  next.manifest_version = 4;
  for (int ix = 0; ix < 4; ++ix) next.tiles.push_back(tileAt(ix, 0, 50.0, ix == 2 ? 2 : 1));
  EXPECT_TRUE(has(model_.onManifest(next, clock_.advance(1.0)), "MAP_STALE/t_+0002_+0000", false));
  EXPECT_FALSE(model_.snapshot(clock_.now_ns).tiles.at(2).stale);
}

}  // namespace
}  // namespace duloc::monitor
