// OFFLINE from the silence since the last report, with the vehicle's DDS liveliness, in wall and
// sensor time (see offline_rule.hpp).
#include "duloc/monitor/offline_rule.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "param_check.hpp"

namespace duloc::monitor {

namespace {

const char* livelinessNote(WriterLiveliness liveliness) {
  return liveliness == WriterLiveliness::kLost ? "DDS liveliness lost" : "no DDS liveliness";
}

}  // namespace

void validate(const OfflineParams& params) {
  detail::requireNonNegative(params.after_s, "offline.after_s");
  if (!(params.stall_gap_s > 0.0))
    throw std::invalid_argument("offline.stall_gap_s: must be > 0 s");
  detail::requireNonNegative(params.startup_grace_s, "offline.startup_grace_s");
  detail::requireNonNegative(params.fleet_hold_s, "offline.fleet_hold_s");
  detail::requireNonNegative(params.alive_hold_s, "offline.alive_hold_s");
  if (params.alive_hold_s < params.after_s) {
    throw std::invalid_argument("offline.alive_hold_s: must be >= offline.after_s");
  }
}

RuleOutcome OfflineRule::onReport(StampNs now_ns, StampNs stamp_ns, bool is_pose) {
  RuleOutcome out;
  const double silent_s = silentS(now_ns);
  if (first_report_ns_ == 0) first_report_ns_ = now_ns;
  last_report_ns_ = now_ns;
  recent_.emplace_back(now_ns, stamp_ns);
  const StampNs keep_ns = fromSeconds(params_.after_s + params_.fleet_hold_s + 1.0);
  while (recent_.size() > 1 && now_ns - recent_.front().first > keep_ns) recent_.pop_front();
  posed_ = posed_ || is_pose;
  out.value = 0.0;
  out.event = latch_.clearNow();
  if (out.event == LatchEvent::kCleared) {
    out.message = fmt::format("cleared: reporting again after {:.1f} s", silent_s);
  }
  return out;
}

double OfflineRule::silentS(StampNs now_ns) const {
  return last_report_ns_ == 0 ? 0.0 : toSeconds(now_ns - last_report_ns_);
}

double OfflineRule::advanceSince(StampNs wall_ns) const {
  if (recent_.empty()) return 0.0;
  // The last report at or before wall_ns, else the first one kept (it came after wall_ns).
  auto from = std::upper_bound(recent_.begin(), recent_.end(), wall_ns,
                               [](StampNs w, const auto& entry) { return w < entry.first; });
  if (from != recent_.begin()) --from;
  return toSeconds(recent_.back().second - from->second);
}

bool OfflineRule::silentTooLong(StampNs now_ns, double silent_s, double lag_s,
                                WriterLiveliness liveliness) const {
  if (!posed_ && toSeconds(now_ns - first_report_ns_) <= params_.startup_grace_s) return false;
  if (silent_s <= params_.after_s) return false;
  if (liveliness == WriterLiveliness::kAlive) return silent_s > params_.alive_hold_s;
  return lag_s > params_.after_s || silent_s > params_.after_s + params_.fleet_hold_s;
}

std::string OfflineRule::raiseMessage(StampNs now_ns, double silent_s, double lag_s,
                                      WriterLiveliness liveliness) const {
  if (!posed_) {
    return fmt::format("no pose {:.1f} s after its first report, and silent for {:.2f} s",
                       toSeconds(now_ns - first_report_ns_), silent_s);
  }
  if (liveliness == WriterLiveliness::kAlive) {
    return fmt::format(
        "no pose or health for {:.2f} s while its DDS writer is alive (limit {:.2f} s): the "
        "vehicle runs but does not publish (estimator or publisher stuck)",
        silent_s, params_.alive_hold_s);
  }
  if (lag_s > params_.after_s) {
    return fmt::format(
        "no pose or health for {:.2f} s (limit {:.2f} s; the other vehicles' sensor time moved "
        "{:.2f} s since its last sample; {})",
        silent_s, params_.after_s, lag_s, livelinessNote(liveliness));
  }
  return fmt::format(
      "no pose or health for {:.2f} s (limit {:.2f} s, held {:.2f} s more: no other vehicle's "
      "samples moved on either; {})",
      silent_s, params_.after_s, params_.fleet_hold_s, livelinessNote(liveliness));
}

RuleOutcome OfflineRule::tick(StampNs now_ns, double lag_s, WriterLiveliness liveliness) {
  RuleOutcome out;
  if (last_report_ns_ == 0) return out;
  const double silent_s = silentS(now_ns);
  out.value = silent_s;
  if (!silentTooLong(now_ns, silent_s, lag_s, liveliness)) return out;
  out.event = latch_.raiseNow(now_ns);
  if (out.event == LatchEvent::kRaised)
    out.message = raiseMessage(now_ns, silent_s, lag_s, liveliness);
  return out;
}

}  // namespace duloc::monitor
