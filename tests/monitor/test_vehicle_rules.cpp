// OFFLINE (with and without the vehicle's DDS liveliness), SENSOR_FAULT and OUT_OF_MAP with an
// injected clock.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "duloc/monitor/offline_rule.hpp"
#include "duloc/monitor/out_of_map_rule.hpp"
#include "duloc/monitor/sensor_fault_rule.hpp"
#include "monitor_test_support.hpp"

namespace duloc::monitor {
namespace {

using testing::healthyHealth;
using testing::healthyPose;
using testing::ManualClock;
using testing::tileAt;

/// Stamps of a vehicle's sensor clock, `t_s` seconds after its start.
StampNs sensorAt(double t_s) { return fromSeconds(1000.0 + t_s); }

constexpr auto kUnknown = WriterLiveliness::kUnknown;
constexpr auto kAlive = WriterLiveliness::kAlive;
constexpr auto kLost = WriterLiveliness::kLost;

// Without liveliness (a writer that offers none): the silence in wall and in sensor time. `lag_s`
// is how far the other vehicles' sensor time moved since this one's last report.
TEST(OfflineRule, RaisesAfterOneSecondOfSilenceWhileTheFleetMovesOnAndClearsOnTheNextReport) {
  ManualClock clock;
  OfflineRule rule{OfflineParams{}};
  EXPECT_EQ(rule.tick(clock.now_ns, 0.0, kUnknown).event, LatchEvent::kNone);  // never seen
  rule.onReport(clock.now_ns, sensorAt(0.0), true);
  EXPECT_EQ(rule.tick(clock.advance(0.9), 0.9, kUnknown).event, LatchEvent::kNone);
  EXPECT_TRUE(rule.online());
  const auto out = rule.tick(clock.advance(0.2), 1.1, kUnknown);
  EXPECT_EQ(out.event, LatchEvent::kRaised);
  EXPECT_NEAR(out.value, 1.1, 1e-9);
  EXPECT_NE(out.message.find("sensor time moved 1.10 s since its last sample; no DDS liveliness"),
            std::string::npos)
      << out.message;
  EXPECT_FALSE(rule.online());
  EXPECT_EQ(rule.tick(clock.advance(1.0), 2.1, kUnknown).event, LatchEvent::kNone);  // once
  EXPECT_EQ(rule.onReport(clock.advance(0.1), sensorAt(2.2), true).event, LatchEvent::kCleared);
  EXPECT_TRUE(rule.online());
}

TEST(OfflineRule, WhenNoVehiclesSamplesMoveOnItWaitsTheFleetHoldInWallTime) {
  ManualClock clock;
  OfflineRule rule{OfflineParams{}};
  rule.onReport(clock.now_ns, sensorAt(0.0), true);
  // The host is late: no sample of anyone arrives, the others' sensor time stands still.
  EXPECT_EQ(rule.tick(clock.advance(1.5), 0.0, kUnknown).event, LatchEvent::kNone);
  EXPECT_EQ(rule.tick(clock.advance(1.4), 0.0, kUnknown).event, LatchEvent::kNone);  // 2.9 s
  // The late samples arrive in a burst: still online, nothing to clear.
  EXPECT_EQ(rule.onReport(clock.advance(0.05), sensorAt(0.05), true).event, LatchEvent::kNone);
  EXPECT_TRUE(rule.online());
  // A silence that lasts past after_s + fleet_hold_s is OFFLINE, whatever the others do.
  EXPECT_EQ(rule.tick(clock.advance(2.9), 0.0, kUnknown).event, LatchEvent::kNone);
  const auto out = rule.tick(clock.advance(0.2), 0.0, kUnknown);
  EXPECT_EQ(out.event, LatchEvent::kRaised);
  EXPECT_NE(out.message.find("held 2.00 s more"), std::string::npos) << out.message;
}

TEST(OfflineRule, TellsHowFarItsOwnStampsMovedSinceAMomentOfTheMonitorsClock) {
  ManualClock clock;
  OfflineRule rule{OfflineParams{}};
  EXPECT_EQ(rule.advanceSince(clock.now_ns), 0.0);  // no report yet
  const StampNs start = clock.now_ns;
  for (int i = 0; i < 40; ++i) rule.onReport(clock.advance(0.05), sensorAt(0.05 * i), true);
  EXPECT_NEAR(rule.advanceSince(start + fromSeconds(1.0)), 1.0, 1e-9);  // its stamps from 0.95 s
  EXPECT_NEAR(rule.advanceSince(clock.now_ns), 0.0, 1e-9);
  // Older than the kept reports: from the first one kept.
  for (int i = 40; i < 120; ++i) rule.onReport(clock.advance(0.05), sensorAt(0.05 * i), true);
  EXPECT_NEAR(rule.advanceSince(start), 4.0, 1e-9);  // after_s + fleet_hold_s + 1 s kept
  // A restarted vehicle's clock starts over: it moved back, which is no progress.
  rule.onReport(clock.advance(0.05), sensorAt(0.0), true);
  EXPECT_EQ(rule.lastStampNs(), sensorAt(0.0));
  EXPECT_LT(rule.advanceSince(clock.now_ns - fromSeconds(0.5)), 0.0);
}

TEST(OfflineRule, AVehicleWithoutAPoseYetIsGivenTheStartupGrace) {
  ManualClock clock;
  OfflineRule rule{OfflineParams{}};
  rule.onReport(clock.now_ns, sensorAt(0.0), false);  // health while its estimator starts
  EXPECT_EQ(rule.tick(clock.advance(10.0), 10.0, kLost).event, LatchEvent::kNone);
  EXPECT_EQ(rule.tick(clock.advance(19.9), 29.9, kLost).event, LatchEvent::kNone);
  EXPECT_TRUE(rule.starting());
  const auto out = rule.tick(clock.advance(0.2), 30.1, kLost);
  EXPECT_EQ(out.event, LatchEvent::kRaised);
  EXPECT_NE(out.message.find("no pose 30.1 s after its first report"), std::string::npos)
      << out.message;
  // Once it has posed, the grace is over: a second of silence counts.
  rule.onReport(clock.advance(0.1), sensorAt(30.2), true);
  EXPECT_FALSE(rule.starting());
  EXPECT_EQ(rule.tick(clock.advance(1.1), 1.1, kLost).event, LatchEvent::kRaised);
}

// With liveliness: the agent's heartbeat asserts it apart from the estimator.
TEST(OfflineRule, AVehicleAliveOnDdsIsOfflineOnlyAfterTheAliveHold) {
  ManualClock clock;
  OfflineRule rule{OfflineParams{}};
  rule.onReport(clock.now_ns, sensorAt(0.0), true);
  // Its estimator starved of CPU for 3 s while the fleet moves on: alive, not OFFLINE.
  EXPECT_EQ(rule.tick(clock.advance(3.0), 3.0, kAlive).event, LatchEvent::kNone);
  EXPECT_EQ(rule.tick(clock.advance(1.9), 4.9, kAlive).event, LatchEvent::kNone);
  EXPECT_TRUE(rule.online());
  // Alive but silent past alive_hold_s: stuck, flagged with its own reason.
  const auto out = rule.tick(clock.advance(0.2), 5.1, kAlive);
  EXPECT_EQ(out.event, LatchEvent::kRaised);
  EXPECT_NE(out.message.find("no pose or health for 5.10 s while its DDS writer is alive"),
            std::string::npos)
      << out.message;
}

TEST(OfflineRule, LostLivelinessFallsBackToTheSilenceInSensorTime) {
  ManualClock clock;
  OfflineRule rule{OfflineParams{}};
  rule.onReport(clock.now_ns, sensorAt(0.0), true);
  EXPECT_EQ(rule.tick(clock.advance(1.05), 1.05, kAlive).event, LatchEvent::kNone);
  // The process died (or its radio): its lease ran out, the fleet moved on.
  const auto out = rule.tick(clock.advance(0.05), 1.1, kLost);
  EXPECT_EQ(out.event, LatchEvent::kRaised);
  EXPECT_NE(out.message.find("DDS liveliness lost"), std::string::npos) << out.message;
  // Lost while the whole fleet is late: the fleet hold still applies.
  OfflineRule late{OfflineParams{}};
  late.onReport(clock.now_ns, sensorAt(10.0), true);
  EXPECT_EQ(late.tick(clock.advance(2.9), 0.0, kLost).event, LatchEvent::kNone);
  EXPECT_EQ(late.tick(clock.advance(0.2), 0.0, kLost).event, LatchEvent::kRaised);
}

TEST(OfflineRule, InvalidParametersAreRejectedWithTheirName) {
  OfflineParams p;
  p.fleet_hold_s = -1.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = OfflineParams{};
  p.startup_grace_s = std::nan("");
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = OfflineParams{};
  p.alive_hold_s = 0.5;  // below after_s: an alive vehicle would be flagged sooner than a dead one
  EXPECT_THROW(validate(p), std::invalid_argument);
}

class SensorFaultRuleTest : public ::testing::Test {
 protected:
  LatchEvent report(double imu_hz, double lidar_hz) {
    auto h = healthyHealth("IGV07", 0);
    h.imu_rate_hz = imu_hz;
    h.lidar_rate_hz = lidar_hz;
    return rule_.onHealth(h, clock_.advance(1.0)).event;
  }
  ManualClock clock_;
  SensorFaultRule rule_{SensorFaultParams{}};
};

TEST_F(SensorFaultRuleTest, ALowImuRateHeldRaisesAndRecoveryClears) {
  EXPECT_EQ(report(98.0, 10.0), LatchEvent::kNone);
  EXPECT_EQ(report(40.0, 10.0), LatchEvent::kNone);
  EXPECT_EQ(report(40.0, 10.0), LatchEvent::kNone);
  EXPECT_EQ(report(40.0, 10.0), LatchEvent::kRaised);  // held 2 s >= 1.5 s
  EXPECT_EQ(report(85.0, 10.0), LatchEvent::kNone);    // band (15 % off)
  EXPECT_EQ(report(100.0, 10.0), LatchEvent::kNone);
  EXPECT_EQ(report(100.0, 10.0), LatchEvent::kNone);
  EXPECT_EQ(report(100.0, 10.0), LatchEvent::kCleared);
}

TEST_F(SensorFaultRuleTest, ADeadLidarRaises) {
  report(100.0, 0.0);
  report(100.0, 0.0);
  EXPECT_EQ(report(100.0, 0.0), LatchEvent::kRaised);
}

TEST_F(SensorFaultRuleTest, SmallJitterNeverRaises) {
  for (int i = 0; i < 100; ++i)
    EXPECT_EQ(report(100.0 + (i % 5) - 2, 9.5 + 0.1 * (i % 10)), LatchEvent::kNone);
}

TEST(OutOfMapRule, OutsideByMoreThanTheMarginHeldRaisesAndBackInsideClears) {
  ManualClock clock;
  const CoverageArea coverage({tileAt(0, 0), tileAt(1, 0)});  // 0..100 x 0..50 m
  OutOfMapRule rule{OutOfMapParams{}};
  auto at = [&](double x, double y) {
    return rule.onPose(healthyPose("IGV07", 0, x, y), coverage, clock.advance(0.05)).event;
  };
  for (int i = 0; i < 40; ++i) EXPECT_EQ(at(100.5, 25.0), LatchEvent::kNone);  // within margin
  LatchEvent raised = LatchEvent::kNone;
  int samples = 0;
  while (raised == LatchEvent::kNone && samples < 40) raised = at(110.0, 25.0), ++samples;
  EXPECT_EQ(raised, LatchEvent::kRaised);
  EXPECT_EQ(samples, 11);                       // 0.5 s at 20 Hz
  for (int i = 0; i < 50; ++i) at(90.0, 25.0);  // 2.5 s: past the 2 s minimum
  EXPECT_FALSE(rule.active());
}

TEST(OutOfMapRule, NoCoverageNoAlert) {
  ManualClock clock;
  OutOfMapRule rule{OutOfMapParams{}};
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(
        rule.onPose(healthyPose("IGV07", 0, 1e4, 0.0), CoverageArea(), clock.advance(0.05)).event,
        LatchEvent::kNone);
  }
}

}  // namespace
}  // namespace duloc::monitor
