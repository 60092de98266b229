// The vehicle's localization health state and its names ("TRACKING", ...), as the agent logs
// them and the fleet shows them (the wire's HealthState of fleet.idl and the monitor's
// VehicleState mirror it value for value).
#pragma once

namespace duloc::core {

/// Ordered by severity (a state judged from the estimate is only left for a better one after
/// exit_better_s).
enum class HealthState { kInitializing, kTracking, kDegraded, kCvFallback, kLost };

/// "INITIALIZING", "TRACKING", "DEGRADED", "CV_FALLBACK", "LOST"; "UNKNOWN" outside the enum.
const char* toString(HealthState state);

}  // namespace duloc::core
