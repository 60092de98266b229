// Which maps the LiDAR update matches against, and its names in configuration files, command
// lines, reports and the fleet's dashboard: "dual", "lio", "map" (the wire's LocalizationMode of
// fleet.idl mirrors it value for value).
#pragma once

#include <string>

namespace duloc::core {

/// Which maps the LiDAR update matches against (paper Table I compares them).
enum class MatchMode {
  kDual,  ///< prior map and local map in one update (eq. (7)): DuLoc
  kLio,   ///< local map only: LiDAR-inertial odometry in the map frame (FAST-LIO2-like)
  kMap    ///< prior map only: map-based localization
};

/// "dual", "lio", "map"; "unknown" outside the enum.
const char* toString(MatchMode mode);

/// The inverse of toString(); throws std::invalid_argument naming `name` for another name.
MatchMode parseMatchMode(const std::string& name);

}  // namespace duloc::core
