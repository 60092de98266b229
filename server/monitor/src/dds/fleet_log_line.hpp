// The fleet monitor's periodic log line (internal).
#pragma once

#include <string>

#include "duloc/monitor/fleet_snapshot.hpp"

namespace duloc::monitor {

/// "fleet: 31 of 32 vehicles online, 2 alerts active (DRIFT 1, OFFLINE 1), worst map check
/// offset 0.52 m (IGV07), worst position sigma 0.08 m (IGV03), 0 stale tiles, manifest v3,
/// 0 malformed samples, 0 duplicate samples"
std::string fleetLogLine(const FleetSnapshot& snapshot);

}  // namespace duloc::monitor
