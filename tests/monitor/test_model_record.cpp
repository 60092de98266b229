// What the FleetModel records for its store: every alert transition, the fleet events (seen,
// offline, online, state changes, forgotten), a pose track thinned to one sample per vehicle per
// pose_interval_s, nothing when recording is off; and how alerts restored from a store are
// confirmed by their rule or cleared.
#include <gtest/gtest.h>

#include <algorithm>

#include "duloc/monitor/fleet_model.hpp"
#include "monitor_test_support.hpp"

namespace duloc::monitor {
namespace {

using testing::activeAlert;
using testing::healthyHealth;
using testing::healthyPose;
using testing::ManualClock;

std::vector<FleetEventKind> kinds(const FleetRecord& r) {
  std::vector<FleetEventKind> out;
  for (const auto& e : r.events) out.push_back(e.kind);
  return out;
}

class ModelRecordTest : public ::testing::Test {
 protected:
  FleetModelParams recording() {
    FleetModelParams p;
    p.record = true;
    p.pose_interval_s = 1.0;
    p.forget_after_s = 30.0;
    p.restored_confirm_s = 10.0;
    return p;
  }

  /// `seconds` of 20 Hz poses of `id` in `state`, ticking at 20 Hz.
  void drive(FleetModel& model, const std::string& id, double seconds,
             VehicleState state = VehicleState::kTracking) {
    for (int i = 0; i < static_cast<int>(seconds * 20); ++i) {
      x_m_ += 0.1;  // 2 m/s, continuous across calls: no jump
      auto pose = healthyPose(id, clock_.now_ns, x_m_, 10.0, 2.0);
      pose.state = static_cast<int>(state);
      model.onPose(pose, clock_.advance(0.05));
      model.tick(clock_.now_ns);
    }
  }

  void silence(FleetModel& model, double seconds) {
    for (int i = 0; i < static_cast<int>(seconds * 20); ++i) model.tick(clock_.advance(0.05));
  }

  ManualClock clock_;
  double x_m_ = 10.0;
};

TEST_F(ModelRecordTest, RecordsTheFleetEventsAndEveryAlertTransition) {
  FleetModel model(recording());
  drive(model, "IGV01", 2.0);
  drive(model, "IGV01", 1.0, VehicleState::kDegraded);
  silence(model, 3.5);         // OFFLINE raised (alone: after the fleet hold)
  drive(model, "IGV01", 1.0);  // ONLINE, back to TRACKING
  silence(model, 40.0);        // OFFLINE, then forgotten
  const auto r = model.takeRecord();
  using K = FleetEventKind;
  EXPECT_EQ(kinds(r), (std::vector<K>{K::kSeen, K::kStateChanged, K::kOffline, K::kOnline,
                                      K::kStateChanged, K::kOffline, K::kForgotten}));
  EXPECT_EQ(r.events[1].detail, "TRACKING -> DEGRADED");
  EXPECT_EQ(r.events[0].vehicle_id, "IGV01");
  ASSERT_EQ(r.alerts.size(), 4u);  // OFFLINE raised, cleared, raised, cleared by the forgetting
  EXPECT_TRUE(r.alerts[0].active);
  EXPECT_FALSE(r.alerts[1].active);
  EXPECT_TRUE(model.takeRecord().empty());
}

TEST_F(ModelRecordTest, ThinsThePoseTrackToOneSamplePerInterval) {
  FleetModel model(recording());
  drive(model, "IGV01", 10.0);
  drive(model, "IGV02", 0.5);
  const auto r = model.takeRecord();
  const auto of = [&r](const std::string& id) {
    return std::count_if(r.poses.begin(), r.poses.end(),
                         [&id](const PoseSample& p) { return p.vehicle_id == id; });
  };
  EXPECT_EQ(of("IGV01"), 10);
  EXPECT_EQ(of("IGV02"), 1);
  for (std::size_t i = 1; i < r.poses.size(); ++i) {
    if (r.poses[i].vehicle_id != r.poses[i - 1].vehicle_id) continue;
    EXPECT_GE(r.poses[i].at_ns - r.poses[i - 1].at_ns, kNsPerSecond);
  }
  EXPECT_DOUBLE_EQ(r.poses[0].x_m, 10.1);
  EXPECT_DOUBLE_EQ(r.poses[0].speed_mps, 2.0);
  EXPECT_EQ(r.poses[0].state, VehicleState::kTracking);
}

TEST_F(ModelRecordTest, KeepsNothingWhenRecordingIsOff) {
  FleetModel model;
  drive(model, "IGV01", 2.0);
  silence(model, 2.0);
  EXPECT_TRUE(model.takeRecord().empty());
}

class RestoredAlertsTest : public ModelRecordTest {
 protected:
  void SetUp() override {
    AlertHistory history;
    history.active = {activeAlert(AlertKind::kOffline, "IGV02", 1),
                      activeAlert(AlertKind::kDrift, "IGV03", 2),
                      activeAlert(AlertKind::kSensorFault, "IGV04", 3)};
    Alert old = activeAlert(AlertKind::kDrift, "IGV01", 0);
    old.active = false;
    old.cleared_ns = 5;
    history.cleared = {old};
    model_.restoreAlerts(history, clock_.now_ns);
  }

  std::vector<Alert> active() const { return model_.snapshot(clock_.now_ns).active_alerts; }
  bool isActive(const std::string& id) const {
    const auto a = active();
    return std::any_of(a.begin(), a.end(), [&id](const Alert& x) { return x.alert_id == id; });
  }

  FleetModel model_{recording()};
};

TEST_F(RestoredAlertsTest, StayUpMarkedRestoredWithTheirFirstRaiseTime) {
  const auto s = model_.snapshot(clock_.now_ns);
  ASSERT_EQ(s.active_alerts.size(), 3u);
  EXPECT_TRUE(s.active_alerts[0].restored);
  EXPECT_EQ(s.active_alerts[0].raised_ns, 1);
  ASSERT_EQ(s.recent_cleared.size(), 1u);
  EXPECT_EQ(s.recent_cleared[0].alert_id, "DRIFT/IGV01");
  EXPECT_TRUE(s.vehicles.empty());  // no vehicle until it reports
}

TEST_F(RestoredAlertsTest, OfflineClearsOnTheVehiclesFirstReport) {
  drive(model_, "IGV02", 0.1);
  EXPECT_FALSE(isActive("OFFLINE/IGV02"));
  const auto r = model_.takeRecord();
  ASSERT_FALSE(r.alerts.empty());
  EXPECT_EQ(r.alerts[0].alert_id, "OFFLINE/IGV02");
  EXPECT_FALSE(r.alerts[0].active);
  EXPECT_EQ(r.alerts[0].raised_ns, 1);  // the stored raise is updated, not a new one
  EXPECT_EQ(kinds(r).back(), FleetEventKind::kOnline);
}

TEST_F(RestoredAlertsTest, AVehicleAlertClearsAfterReportsWithoutANewRaise) {
  drive(model_, "IGV03", 9.0);
  EXPECT_TRUE(isActive("DRIFT/IGV03"));
  drive(model_, "IGV03", 2.0);
  EXPECT_FALSE(isActive("DRIFT/IGV03"));
  EXPECT_TRUE(isActive("SENSOR_FAULT/IGV04"));  // IGV04 has not reported
}

TEST_F(RestoredAlertsTest, ARaiseByItsRuleConfirmsIt) {
  std::vector<Alert> raised;
  for (int i = 0; i < 3; ++i) {
    auto h = healthyHealth("IGV04", clock_.now_ns);
    h.imu_rate_hz = 40.0;
    const auto got = model_.onHealth(h, clock_.advance(1.0));
    raised.insert(raised.end(), got.begin(), got.end());
    model_.tick(clock_.now_ns);
  }
  // Written again as raised in this run (on DDS and to the store), with its first raise time.
  ASSERT_EQ(raised.size(), 1u);
  EXPECT_EQ(raised[0].alert_id, "SENSOR_FAULT/IGV04");
  EXPECT_EQ(raised[0].raised_ns, 3);
  const auto a = active();
  const auto it = std::find_if(a.begin(), a.end(),
                               [](const Alert& x) { return x.alert_id == "SENSOR_FAULT/IGV04"; });
  ASSERT_NE(it, a.end());
  EXPECT_FALSE(it->restored);
  EXPECT_EQ(it->raised_ns, 3);
}

TEST_F(RestoredAlertsTest, TheAlertsOfAVehicleThatNeverReportsClearAfterTheForgetTime) {
  silence(model_, 29.0);
  EXPECT_TRUE(isActive("SENSOR_FAULT/IGV04"));
  silence(model_, 2.0);
  EXPECT_TRUE(active().empty());
}

}  // namespace
}  // namespace duloc::monitor
