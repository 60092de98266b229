// The checks a fleet run must pass (duloc-fleet --check, the demo, the CI test), computed from
// the run's summary: accuracy of the vehicles no localization fault touches, every injected
// fault flagged, drift flagged in time, no false alarm on healthy vehicles.
#pragma once

#include <nlohmann/json.hpp>

#include "duloc/replay/fault_plan.hpp"
#include "duloc/replay/fleet_options.hpp"

namespace duloc::replay {

struct CheckBounds {
  double ate_mean_m = 0.10;    ///< [m] per vehicle without a localization fault
  double ate_max_m = 0.50;     ///< [m]
  double availability = 0.95;  ///< share of time within 0.2 m
  double drift_detected_share = 0.95;
};

/// [{name, passed, value, bound}, ...]
nlohmann::json runChecks(const nlohmann::json& summary, const FaultPlan& plan,
                         const FleetOptions& options, const CheckBounds& bounds = {});
bool allPassed(const nlohmann::json& checks);

}  // namespace duloc::replay
