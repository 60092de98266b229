// An alert as the monitor keeps and publishes it (the core form of duloc::msg::FleetAlert), and
// the outcome a rule hands back after each observation.
#pragma once

#include <optional>
#include <string>

#include "duloc/common/time.hpp"

namespace duloc::monitor {

/// AlertKind of fleet.idl, same order.
enum class AlertKind : int {
  kDrift = 0,
  kMapStale = 1,
  kOffline = 2,
  kSensorFault = 3,
  kOutOfMap = 4,
};

/// "DRIFT", "MAP_STALE", "OFFLINE", "SENSOR_FAULT", "OUT_OF_MAP".
const char* toString(AlertKind kind);
/// The kind named `name` (toString's names), nullopt for any other text.
std::optional<AlertKind> alertKindFromName(const std::string& name);

/// "<KIND>/<vehicle or tile>", e.g. "DRIFT/IGV07".
std::string alertId(AlertKind kind, const std::string& subject);

struct Alert {
  std::string alert_id;
  AlertKind kind = AlertKind::kDrift;
  std::string vehicle_id;  ///< "" for tile alerts
  std::string tile_id;     ///< "" for vehicle alerts (or the outdated tile of a vehicle)
  bool active = false;     ///< true: raised, false: cleared
  StampNs raised_ns = 0;   ///< monitor clock
  StampNs cleared_ns = 0;  ///< 0 while active
  double value = 0.0;      ///< the signal that raised it (m, s, Hz, share)
  std::string message;
  /// Active at the monitor's last stop and restored from its store: no rule has raised it in
  /// this run yet (FleetModel::restoreAlerts says how such an alert is confirmed or cleared).
  bool restored = false;
};

/// What one observation did to a rule's alert.
enum class LatchEvent { kNone, kRaised, kCleared };

struct RuleOutcome {
  LatchEvent event = LatchEvent::kNone;
  double value = 0.0;   ///< the rule's signal now
  std::string message;  ///< why (on raise) or "cleared: ..." (on clear)
  std::string tile_id;  ///< the tile concerned, when there is one
};

}  // namespace duloc::monitor
