// MAP_STALE per vehicle: tile versions in use against the manifest (see outdated_tile_rule.hpp).
#include "duloc/monitor/outdated_tile_rule.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "param_check.hpp"

namespace duloc::monitor {

void validate(const OutdatedTileParams& params) {
  detail::requireNonNegative(params.grace_s, "outdated_tile.grace_s");
}

RuleOutcome OutdatedTileRule::onHealth(const HealthReport& health, const MapTiles& tiles,
                                       StampNs now_ns) {
  RuleOutcome out;
  if (tiles.tiles.empty()) return out;
  int outdated = 0;
  for (const auto& in_use : health.tiles_in_use) {
    const auto it = std::lower_bound(
        tiles.tiles.begin(), tiles.tiles.end(), in_use.tile_id,
        [](const MapTile& tile, const std::string& name) { return tile.name < name; });
    if (it == tiles.tiles.end() || it->name != in_use.tile_id) continue;
    if (in_use.version < it->version) {
      if (outdated == 0) out.tile_id = in_use.tile_id;
      ++outdated;
    }
  }
  out.value = outdated;
  const LatchParams latch{params_.grace_s, 0.0, 0.0};
  out.event = latch_.observe(outdated > 0, outdated == 0, now_ns, latch);
  if (out.event == LatchEvent::kRaised) {
    out.message =
        fmt::format("{} tile(s) in use older than the manifest's for {:.0f} s (first: {})",
                    outdated, params_.grace_s, out.tile_id);
  } else if (out.event == LatchEvent::kCleared) {
    out.message = "cleared: every tile in use is at the manifest's version";
  }
  return out;
}

}  // namespace duloc::monitor
