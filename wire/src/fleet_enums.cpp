// The fleet enums against the core's, and their names (see fleet_enums.hpp).
#include "duloc/wire/fleet_enums.hpp"

#include <array>

#include "duloc/common/enum_names.hpp"

namespace duloc::wire {

static_assert(sameValue(core::HealthState::kInitializing, msg::HEALTH_INITIALIZING));
static_assert(sameValue(core::HealthState::kTracking, msg::HEALTH_TRACKING));
static_assert(sameValue(core::HealthState::kDegraded, msg::HEALTH_DEGRADED));
static_assert(sameValue(core::HealthState::kCvFallback, msg::HEALTH_CV_FALLBACK));
static_assert(sameValue(core::HealthState::kLost, msg::HEALTH_LOST));

static_assert(sameValue(core::MatchMode::kDual, msg::MODE_DUAL));
static_assert(sameValue(core::MatchMode::kLio, msg::MODE_LIO));
static_assert(sameValue(core::MatchMode::kMap, msg::MODE_MAP));

namespace {

constexpr std::array<const char*, 5> kAlertKindNames = {"DRIFT", "MAP_STALE", "OFFLINE",
                                                        "SENSOR_FAULT", "OUT_OF_MAP"};
static_assert(kAlertKindNames.size() == enumCount(msg::ALERT_OUT_OF_MAP));

}  // namespace

msg::HealthState toMsg(core::HealthState state) { return static_cast<msg::HealthState>(state); }

core::HealthState fromMsg(msg::HealthState state) { return static_cast<core::HealthState>(state); }

msg::LocalizationMode toMsg(core::MatchMode mode) {
  return static_cast<msg::LocalizationMode>(mode);
}

core::MatchMode fromMsg(msg::LocalizationMode mode) { return static_cast<core::MatchMode>(mode); }

const char* stateName(msg::HealthState state) { return core::toString(fromMsg(state)); }

const char* modeName(msg::LocalizationMode mode) { return core::toString(fromMsg(mode)); }

const char* alertKindName(msg::AlertKind kind) {
  return enumName(kind, kAlertKindNames, "UNKNOWN");
}

}  // namespace duloc::wire
