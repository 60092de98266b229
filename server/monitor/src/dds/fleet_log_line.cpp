// The fleet state as one log line with units (see fleet_log_line.hpp).
#include "fleet_log_line.hpp"

#include <fmt/format.h>

#include <map>

namespace duloc::monitor {

std::string fleetLogLine(const FleetSnapshot& s) {
  std::map<std::string, int> by_kind;
  for (const auto& alert : s.active_alerts) ++by_kind[toString(alert.kind)];
  std::string kinds;
  for (const auto& [kind, count] : by_kind) {
    kinds += fmt::format("{}{} {}", kinds.empty() ? "" : ", ", kind, count);
  }
  const VehicleView* worst_offset = nullptr;
  const VehicleView* worst_sigma = nullptr;
  for (const auto& v : s.vehicles) {
    if (!v.has_health) continue;
    if (!worst_offset || v.health.map_check_offset_m > worst_offset->health.map_check_offset_m) {
      worst_offset = &v;
    }
    if (!worst_sigma || v.health.position_sigma_m > worst_sigma->health.position_sigma_m) {
      worst_sigma = &v;
    }
  }
  int stale = 0;
  for (const auto& tile : s.tiles) stale += tile.stale ? 1 : 0;
  return fmt::format(
      "fleet: {} of {} vehicles online, {} alerts active{}, worst map check offset {}, worst "
      "position sigma {}, {} stale tiles, manifest v{}, {} malformed samples, {} duplicate samples",
      s.vehiclesOnline(), s.vehicles.size(), s.active_alerts.size(),
      kinds.empty() ? "" : " (" + kinds + ")",
      worst_offset ? fmt::format("{:.2f} m ({})", worst_offset->health.map_check_offset_m,
                                 worst_offset->vehicle_id)
                   : std::string("-"),
      worst_sigma ? fmt::format("{:.2f} m ({})", worst_sigma->health.position_sigma_m,
                                worst_sigma->vehicle_id)
                  : std::string("-"),
      stale, s.manifest_version, s.counters.malformed, s.counters.duplicate_samples);
}

}  // namespace duloc::monitor
