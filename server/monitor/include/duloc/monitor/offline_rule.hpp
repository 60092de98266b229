// OFFLINE: no pose or health report from a vehicle for `after_s` (monitor clock). Raised by the
// periodic tick, cleared by the next report.
#pragma once

#include "duloc/monitor/alert_latch.hpp"

namespace duloc::monitor {

struct OfflineParams {
  double after_s = 1.0;  ///< [s] silence that raises (20 Hz poses: 20 missed samples)
  /// [s] a gap between two ticks longer than this means the monitor itself did not run (an
  /// overloaded host): it cannot tell silent vehicles from samples still queued for it, so no
  /// OFFLINE is raised for after_s from then on.
  double stall_gap_s = 0.5;
};

void validate(const OfflineParams& params);

class OfflineRule {
 public:
  explicit OfflineRule(const OfflineParams& params) : params_(params) {}

  RuleOutcome onReport(StampNs now_ns);
  RuleOutcome tick(StampNs now_ns);

  bool active() const { return latch_.active(); }
  bool online(StampNs now_ns) const;
  StampNs lastReportNs() const { return last_report_ns_; }

 private:
  OfflineParams params_;
  AlertLatch latch_;
  StampNs last_report_ns_ = 0;
};

}  // namespace duloc::monitor
