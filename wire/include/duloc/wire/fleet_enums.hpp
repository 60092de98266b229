// The enums of the fleet topics (wire/idl/duloc/fleet.idl) against the core's: msg::HealthState
// mirrors core::HealthState and msg::LocalizationMode core::MatchMode value for value (checked at
// compile time), so they cross by a cast and are named by the core's names; and the names of the
// alert kinds for readers of the alerts topic.
#pragma once

#include <duloc/wire/gen/fleet.h>

#include "duloc/core/health_state.hpp"
#include "duloc/core/match_mode.hpp"

namespace duloc::wire {

msg::HealthState toMsg(core::HealthState state);
/// A value outside the enum stays outside it (core::toString names it "UNKNOWN").
core::HealthState fromMsg(msg::HealthState state);
msg::LocalizationMode toMsg(core::MatchMode mode);
core::MatchMode fromMsg(msg::LocalizationMode mode);

/// "HEALTH_TRACKING" -> "TRACKING" etc. (core::toString); "UNKNOWN" outside the enum.
const char* stateName(msg::HealthState state);
/// "MODE_DUAL" -> "dual" etc. (core::toString); "unknown" outside the enum.
const char* modeName(msg::LocalizationMode mode);
/// "ALERT_DRIFT" -> "DRIFT" etc., the <KIND> of an alert id; "UNKNOWN" outside the enum.
const char* alertKindName(msg::AlertKind kind);

}  // namespace duloc::wire
