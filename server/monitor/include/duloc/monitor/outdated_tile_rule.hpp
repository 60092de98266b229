// MAP_STALE per vehicle: the vehicle still uses a tile version older than the manifest's for
// longer than a grace period (enough for its tile client to fetch the new version).
#pragma once

#include "duloc/monitor/latched_rule.hpp"
#include "duloc/monitor/reports.hpp"

namespace duloc::monitor {

struct OutdatedTileParams {
  double grace_s = 30.0;  ///< [s] an outdated tile in use this long raises
};

void validate(const OutdatedTileParams& params);

class OutdatedTileRule : public LatchedRule<OutdatedTileParams> {
 public:
  using LatchedRule::LatchedRule;

  /// `tiles`: the current manifest (empty: nothing to compare against).
  RuleOutcome onHealth(const HealthReport& health, const MapTiles& tiles, StampNs now_ns);
};

}  // namespace duloc::monitor
