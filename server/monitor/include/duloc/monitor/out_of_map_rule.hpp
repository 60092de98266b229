// OUT_OF_MAP: the vehicle's position is outside the mapped coverage by more than a margin, held;
// cleared once it is back inside.
#pragma once

#include "duloc/monitor/coverage_area.hpp"
#include "duloc/monitor/latched_rule.hpp"

namespace duloc::monitor {

struct OutOfMapParams {
  double raise_margin_m = 1.0;  ///< [m] outside by more than this raises
  double clear_margin_m = 0.0;  ///< [m] inside by at least this clears
  LatchParams latch{0.5, 1.0, 2.0};
};

void validate(const OutOfMapParams& params);

class OutOfMapRule : public LatchedRule<OutOfMapParams> {
 public:
  using LatchedRule::LatchedRule;

  /// No observation while the coverage is empty (no manifest yet).
  RuleOutcome onPose(const PoseReport& pose, const CoverageArea& coverage, StampNs now_ns);
};

}  // namespace duloc::monitor
