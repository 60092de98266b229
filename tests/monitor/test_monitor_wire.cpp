// The monitor's reports and alerts against the wire's types: enum values cross unchanged and the
// monitor core names them as the wire does; writers are told apart by participant and by GUID.
#include <gtest/gtest.h>

#include <string>

#include "duloc/monitor/wire_conversions.hpp"
#include "duloc/wire/fleet_enums.hpp"

namespace duloc::monitor {
namespace {

TEST(MonitorWire, AlertKindsCrossWithTheWiresNames) {
  for (const auto kind : {AlertKind::kDrift, AlertKind::kMapStale, AlertKind::kOffline,
                          AlertKind::kSensorFault, AlertKind::kOutOfMap}) {
    Alert alert;
    alert.kind = kind;
    const msg::FleetAlert sample = toWire(alert);
    EXPECT_STREQ(wire::alertKindName(sample.kind()), toString(kind));
  }
}

TEST(MonitorWire, StatesAndModesKeepTheirValuesAndNames) {
  for (const auto state : {msg::HEALTH_INITIALIZING, msg::HEALTH_TRACKING, msg::HEALTH_DEGRADED,
                           msg::HEALTH_CV_FALLBACK, msg::HEALTH_LOST}) {
    for (const auto mode : {msg::MODE_DUAL, msg::MODE_LIO, msg::MODE_MAP}) {
      msg::VehicleHealth health;
      health.state(state);
      health.mode(mode);
      const HealthReport report = fromWire(health, 1);
      EXPECT_STREQ(toString(static_cast<VehicleState>(report.state)), wire::stateName(state));
      EXPECT_STREQ(modeName(report.mode), wire::modeName(mode));
    }
  }
}

TEST(MonitorWire, ValuesOutsideTheEnumsReadAsUnknown) {
  msg::VehicleHealth health;
  health.state(static_cast<msg::HealthState>(7));
  health.mode(static_cast<msg::LocalizationMode>(3));
  const HealthReport report = fromWire(health, 1);
  EXPECT_STREQ(toString(static_cast<VehicleState>(report.state)), "UNKNOWN");
  EXPECT_STREQ(wire::stateName(health.state()), "UNKNOWN");
  EXPECT_STREQ(modeName(report.mode), "unknown");
  EXPECT_STREQ(wire::modeName(health.mode()), "unknown");
}

TEST(MonitorWire, AParticipantsWritersShareAWriterIdButNotAnEndpointId) {
  eprosima::fastrtps::rtps::GUID_t pose;
  for (std::uint8_t i = 0; i < 12; ++i) pose.guidPrefix.value[i] = static_cast<std::uint8_t>(i + 1);
  pose.entityId = eprosima::fastrtps::rtps::EntityId_t(0x103);
  eprosima::fastrtps::rtps::GUID_t health = pose;
  health.entityId = eprosima::fastrtps::rtps::EntityId_t(0x203);
  EXPECT_EQ(writerId(pose.guidPrefix.value), writerId(health.guidPrefix.value));
  EXPECT_NE(endpointId(pose), endpointId(health));
  EXPECT_NE(endpointId(pose), 0u);
  const PoseReport report = fromWire(msg::VehiclePose{}, 5, endpointId(pose));
  EXPECT_EQ(report.writer, 5u);
  EXPECT_EQ(report.endpoint, endpointId(pose));
}

}  // namespace
}  // namespace duloc::monitor
