// OFFLINE, SENSOR_FAULT and OUT_OF_MAP with an injected clock.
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

TEST(OfflineRule, RaisesAfterOneSecondOfSilenceWhileTheFleetMovesOnAndClearsOnTheNextReport) {
  ManualClock clock;
  OfflineRule rule{OfflineParams{}};
  EXPECT_EQ(rule.tick(clock.now_ns, 0).event, LatchEvent::kNone);  // never seen: not offline
  rule.onReport(clock.now_ns, sensorAt(0.0), true);
  EXPECT_EQ(rule.tick(clock.advance(0.9), sensorAt(0.9)).event, LatchEvent::kNone);
  EXPECT_TRUE(rule.online());
  const auto out = rule.tick(clock.advance(0.2), sensorAt(1.1));  // the others' samples at 1.1 s
  EXPECT_EQ(out.event, LatchEvent::kRaised);
  EXPECT_NEAR(out.value, 1.1, 1e-9);
  EXPECT_NE(out.message.find("sensor time is 1.10 s past"), std::string::npos) << out.message;
  EXPECT_FALSE(rule.online());
  EXPECT_EQ(rule.tick(clock.advance(1.0), sensorAt(2.1)).event, LatchEvent::kNone);  // once
  EXPECT_EQ(rule.onReport(clock.advance(0.1), sensorAt(2.2), true).event, LatchEvent::kCleared);
  EXPECT_TRUE(rule.online());
}

TEST(OfflineRule, WhenNoVehiclesSamplesMoveOnItWaitsTheFleetHoldInWallTime) {
  ManualClock clock;
  OfflineRule rule{OfflineParams{}};
  rule.onReport(clock.now_ns, sensorAt(0.0), true);
  // The host is late: no sample of anyone arrives, the fleet's sensor time stays at 0 s.
  EXPECT_EQ(rule.tick(clock.advance(1.5), sensorAt(0.0)).event, LatchEvent::kNone);
  EXPECT_EQ(rule.tick(clock.advance(1.4), sensorAt(0.0)).event, LatchEvent::kNone);  // 2.9 s
  // The late samples arrive in a burst: still online, nothing to clear.
  EXPECT_EQ(rule.onReport(clock.advance(0.05), sensorAt(0.05), true).event, LatchEvent::kNone);
  EXPECT_TRUE(rule.online());
  // A silence that lasts past after_s + fleet_hold_s is OFFLINE, whatever the others do.
  EXPECT_EQ(rule.tick(clock.advance(2.9), sensorAt(0.05)).event, LatchEvent::kNone);
  const auto out = rule.tick(clock.advance(0.2), sensorAt(0.05));
  EXPECT_EQ(out.event, LatchEvent::kRaised);
  EXPECT_NE(out.message.find("held 2.00 s more"), std::string::npos) << out.message;
}

TEST(OfflineRule, AVehicleWithoutAPoseYetIsGivenTheStartupGrace) {
  ManualClock clock;
  OfflineRule rule{OfflineParams{}};
  rule.onReport(clock.now_ns, sensorAt(0.0), false);  // health while its estimator starts
  EXPECT_EQ(rule.tick(clock.advance(10.0), sensorAt(10.0)).event, LatchEvent::kNone);
  EXPECT_EQ(rule.tick(clock.advance(19.9), sensorAt(29.9)).event, LatchEvent::kNone);
  EXPECT_TRUE(rule.starting());
  const auto out = rule.tick(clock.advance(0.2), sensorAt(30.1));
  EXPECT_EQ(out.event, LatchEvent::kRaised);
  EXPECT_NE(out.message.find("no pose 30.1 s after its first report"), std::string::npos)
      << out.message;
  // Once it has posed, the grace is over: a second of silence counts.
  rule.onReport(clock.advance(0.1), sensorAt(30.2), true);
  EXPECT_FALSE(rule.starting());
  EXPECT_EQ(rule.tick(clock.advance(1.1), sensorAt(31.3)).event, LatchEvent::kRaised);
}

TEST(OfflineRule, ARestartedVehicleIsMeasuredFromItsNewStamps) {
  ManualClock clock;
  OfflineRule rule{OfflineParams{}};
  rule.onReport(clock.now_ns, sensorAt(500.0), true);
  rule.onReport(clock.advance(0.05), sensorAt(0.0), true);  // its clock started over
  EXPECT_EQ(rule.lastStampNs(), sensorAt(0.0));
  EXPECT_EQ(rule.tick(clock.advance(0.5), sensorAt(0.5)).event, LatchEvent::kNone);
}

TEST(OfflineRule, InvalidParametersAreRejectedWithTheirName) {
  OfflineParams p;
  p.fleet_hold_s = -1.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = OfflineParams{};
  p.startup_grace_s = std::nan("");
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
