// OFFLINE from the silence since the last report (see offline_rule.hpp).
#include "duloc/monitor/offline_rule.hpp"

#include <fmt/format.h>

#include "param_check.hpp"

namespace duloc::monitor {

void validate(const OfflineParams& params) {
  detail::requireNonNegative(params.after_s, "offline.after_s");
  if (!(params.stall_gap_s > 0.0))
    throw std::invalid_argument("offline.stall_gap_s: must be > 0 s");
}

bool OfflineRule::online(StampNs now_ns) const {
  return last_report_ns_ != 0 && now_ns - last_report_ns_ <= fromSeconds(params_.after_s);
}

RuleOutcome OfflineRule::onReport(StampNs now_ns) {
  RuleOutcome out;
  const double silent_s = last_report_ns_ == 0 ? 0.0 : toSeconds(now_ns - last_report_ns_);
  last_report_ns_ = now_ns;
  out.value = 0.0;
  out.event = latch_.clearNow();
  if (out.event == LatchEvent::kCleared) {
    out.message = fmt::format("cleared: reporting again after {:.1f} s", silent_s);
  }
  return out;
}

RuleOutcome OfflineRule::tick(StampNs now_ns) {
  RuleOutcome out;
  if (last_report_ns_ == 0) return out;
  const double silent_s = toSeconds(now_ns - last_report_ns_);
  out.value = silent_s;
  if (silent_s > params_.after_s) {
    out.event = latch_.raiseNow(now_ns);
    if (out.event == LatchEvent::kRaised) {
      out.message =
          fmt::format("no pose or health for {:.2f} s (limit {:.2f} s)", silent_s, params_.after_s);
    }
  }
  return out;
}

}  // namespace duloc::monitor
