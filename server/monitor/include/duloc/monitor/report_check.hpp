// Checks of incoming reports before any rule sees them: a malformed report is dropped with a
// reason (counted and logged by the model), never allowed to throw or to reach the rules.
#pragma once

#include <string>

#include "duloc/monitor/reports.hpp"

namespace duloc::monitor {

/// Empty when the id is usable: non-empty, at most 64 printable ASCII characters.
std::string checkVehicleId(const std::string& vehicle_id);
/// True for the fleet convention "IGV" + two digits (others are accepted, but counted).
bool isConventionalId(const std::string& vehicle_id);

/// Empty when usable, else the reason ("position not finite", "unknown state 9", ...).
std::string checkPose(const PoseReport& pose);
std::string checkHealth(const HealthReport& health);

}  // namespace duloc::monitor
