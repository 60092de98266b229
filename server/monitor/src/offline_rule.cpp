// OFFLINE from the silence since the last report, in wall and sensor time (see offline_rule.hpp).
#include "duloc/monitor/offline_rule.hpp"

#include <fmt/format.h>

#include "param_check.hpp"

namespace duloc::monitor {

void validate(const OfflineParams& params) {
  detail::requireNonNegative(params.after_s, "offline.after_s");
  if (!(params.stall_gap_s > 0.0))
    throw std::invalid_argument("offline.stall_gap_s: must be > 0 s");
  detail::requireNonNegative(params.startup_grace_s, "offline.startup_grace_s");
  detail::requireNonNegative(params.fleet_hold_s, "offline.fleet_hold_s");
}

RuleOutcome OfflineRule::onReport(StampNs now_ns, StampNs stamp_ns, bool is_pose) {
  RuleOutcome out;
  const double silent_s = last_report_ns_ == 0 ? 0.0 : toSeconds(now_ns - last_report_ns_);
  if (first_report_ns_ == 0) first_report_ns_ = now_ns;
  last_report_ns_ = now_ns;
  last_stamp_ns_ = stamp_ns;  // the latest, not the largest: a restarted vehicle starts over
  posed_ = posed_ || is_pose;
  out.value = 0.0;
  out.event = latch_.clearNow();
  if (out.event == LatchEvent::kCleared) {
    out.message = fmt::format("cleared: reporting again after {:.1f} s", silent_s);
  }
  return out;
}

bool OfflineRule::silentTooLong(StampNs now_ns, double silent_s, double lag_s) const {
  if (!posed_ && toSeconds(now_ns - first_report_ns_) <= params_.startup_grace_s) return false;
  if (silent_s <= params_.after_s) return false;
  return lag_s > params_.after_s || silent_s > params_.after_s + params_.fleet_hold_s;
}

RuleOutcome OfflineRule::tick(StampNs now_ns, StampNs fleet_stamp_ns) {
  RuleOutcome out;
  if (last_report_ns_ == 0) return out;
  const double silent_s = toSeconds(now_ns - last_report_ns_);
  const double lag_s =
      fleet_stamp_ns > last_stamp_ns_ ? toSeconds(fleet_stamp_ns - last_stamp_ns_) : 0.0;
  out.value = silent_s;
  if (!silentTooLong(now_ns, silent_s, lag_s)) return out;
  out.event = latch_.raiseNow(now_ns);
  if (out.event != LatchEvent::kRaised) return out;
  if (!posed_) {
    out.message = fmt::format("no pose {:.1f} s after its first report, and silent for {:.2f} s",
                              toSeconds(now_ns - first_report_ns_), silent_s);
  } else if (lag_s > params_.after_s) {
    out.message = fmt::format(
        "no pose or health for {:.2f} s (limit {:.2f} s; the fleet's sensor time is {:.2f} s past "
        "its last sample)",
        silent_s, params_.after_s, lag_s);
  } else {
    out.message = fmt::format(
        "no pose or health for {:.2f} s (limit {:.2f} s, held {:.2f} s more: no other vehicle's "
        "samples moved on either)",
        silent_s, params_.after_s, params_.fleet_hold_s);
  }
  return out;
}

}  // namespace duloc::monitor
