// OUT_OF_MAP from the signed distance to the coverage boundary (see out_of_map_rule.hpp).
#include "duloc/monitor/out_of_map_rule.hpp"

#include <fmt/format.h>

#include "param_check.hpp"

namespace duloc::monitor {

void validate(const OutOfMapParams& params) {
  detail::requireNonNegative(params.raise_margin_m, "out_of_map.raise_margin_m");
  detail::requireNonNegative(params.clear_margin_m, "out_of_map.clear_margin_m");
  validate(params.latch, "out_of_map.latch");
}

RuleOutcome OutOfMapRule::onPose(const PoseReport& pose, const CoverageArea& coverage,
                                 StampNs now_ns) {
  RuleOutcome out;
  if (coverage.empty()) return out;
  const double outside_m = coverage.signedDistance(pose.p_map_imu[0], pose.p_map_imu[1]);
  const bool bad = outside_m > params_.raise_margin_m;
  const bool good = outside_m <= -params_.clear_margin_m;
  out.value = outside_m;
  out.event = latch_.observe(bad, good, now_ns, params_.latch);
  if (out.event == LatchEvent::kRaised) {
    out.message = fmt::format("({:.1f}, {:.1f}) m is {:.1f} m outside the mapped coverage",
                              pose.p_map_imu[0], pose.p_map_imu[1], outside_m);
  } else if (out.event == LatchEvent::kCleared) {
    out.message = "cleared: back inside the mapped coverage";
  }
  return out;
}

}  // namespace duloc::monitor
