// Settling restored alerts (see restored_alerts.hpp).
#include "restored_alerts.hpp"

#include <fmt/format.h>

namespace duloc::monitor::detail {

void RestoredAlerts::restore(const std::vector<Alert>& alerts, StampNs now_ns) {
  pending_.clear();
  for (const auto& alert : alerts) {
    const double wait_s = alert.vehicle_id.empty() ? params_.tile_confirm_s : params_.forget_s;
    pending_[alert.alert_id] = Pending{alert, now_ns + fromSeconds(wait_s), false};
  }
}

RestoredClear RestoredAlerts::clearOf(const Alert& alert, std::string message) {
  RestoredClear clear;
  clear.kind = alert.kind;
  clear.vehicle_id = alert.vehicle_id;
  clear.tile_id = alert.tile_id;
  clear.outcome.event = LatchEvent::kCleared;
  clear.outcome.message = std::move(message);
  return clear;
}

std::vector<RestoredClear> RestoredAlerts::onReport(const std::string& vehicle_id, StampNs now_ns) {
  std::vector<RestoredClear> out;
  for (auto it = pending_.begin(); it != pending_.end();) {
    auto& p = it->second;
    if (p.alert.vehicle_id != vehicle_id || p.subject_seen) {
      ++it;
      continue;
    }
    if (p.alert.kind == AlertKind::kOffline) {
      out.push_back(clearOf(p.alert, "cleared: reporting again after the monitor restarted"));
      it = pending_.erase(it);
      continue;
    }
    p.subject_seen = true;
    p.deadline_ns = now_ns + fromSeconds(params_.confirm_s);
    ++it;
  }
  return out;
}

std::vector<RestoredClear> RestoredAlerts::tick(const AlertBook& book, StampNs now_ns) {
  std::vector<RestoredClear> out;
  for (auto it = pending_.begin(); it != pending_.end();) {
    const auto& p = it->second;
    if (!book.isRestored(it->first)) {
      it = pending_.erase(it);
      continue;
    }
    if (now_ns < p.deadline_ns) {
      ++it;
      continue;
    }
    std::string why;
    if (p.subject_seen) {
      why = fmt::format(
          "cleared: not raised again in {:.0f} s of reports after the monitor "
          "restarted",
          params_.confirm_s);
    } else if (p.alert.vehicle_id.empty()) {
      why = fmt::format("cleared: not raised again within {:.0f} s of the monitor's restart",
                        params_.tile_confirm_s);
    } else {
      why = "cleared: vehicle forgotten after a long silence";
    }
    out.push_back(clearOf(p.alert, why));
    it = pending_.erase(it);
  }
  return out;
}

}  // namespace duloc::monitor::detail
