// OFFLINE: no pose or health report from a vehicle for `after_s`. Raised by the periodic tick,
// cleared by the next report. A busy host must not raise it on a healthy vehicle, so silence counts
// in two clocks: the monitor's (wall time since the last report) and the fleet's sensor time (how
// far the other vehicles' samples have moved past this vehicle's last one). When the whole fleet's
// sensor time stands still with it (a host or network that is late, not one vehicle that stopped)
// the rule waits `fleet_hold_s` longer; a vehicle still starting (no pose yet) is given
// `startup_grace_s`.
#pragma once

#include "duloc/monitor/alert_latch.hpp"

namespace duloc::monitor {

struct OfflineParams {
  /// [s] silence that raises (20 Hz poses: 20 missed samples), in wall time and in the fleet's
  /// sensor time.
  double after_s = 1.0;
  /// [s] a gap between two ticks longer than this means the monitor itself did not run (an
  /// overloaded host): it cannot tell silent vehicles from samples still queued for it, so no
  /// OFFLINE is raised for after_s from then on.
  double stall_gap_s = 0.5;
  /// [s] a vehicle that has reported but published no pose yet (its estimator is starting: tiles,
  /// first sweeps) is not OFFLINE for this long after its first report.
  double startup_grace_s = 30.0;
  /// [s] extra wall time before OFFLINE when no other vehicle's sensor time has moved after_s past
  /// this vehicle's last sample (the samples of everyone are late, or everyone stopped).
  double fleet_hold_s = 2.0;
};

void validate(const OfflineParams& params);

class OfflineRule {
 public:
  explicit OfflineRule(const OfflineParams& params) : params_(params) {}

  /// A pose (`is_pose`) or health report received at `now_ns`, stamped `stamp_ns` (sensor clock).
  RuleOutcome onReport(StampNs now_ns, StampNs stamp_ns, bool is_pose);
  /// `fleet_stamp_ns`: the newest sensor stamp of any vehicle's last report (0: none known).
  RuleOutcome tick(StampNs now_ns, StampNs fleet_stamp_ns);

  bool active() const { return latch_.active(); }
  /// Reported, and not OFFLINE.
  bool online() const { return last_report_ns_ != 0 && !latch_.active(); }
  StampNs lastReportNs() const { return last_report_ns_; }
  /// Sensor stamp of the last report (0 before the first).
  StampNs lastStampNs() const { return last_stamp_ns_; }
  bool starting() const { return !posed_; }

 private:
  /// Whether a silence of `silent_s` wall seconds, with the fleet's sensor time `lag_s` past the
  /// last sample, is OFFLINE.
  bool silentTooLong(StampNs now_ns, double silent_s, double lag_s) const;

  OfflineParams params_;
  AlertLatch latch_;
  StampNs first_report_ns_ = 0;
  StampNs last_report_ns_ = 0;
  StampNs last_stamp_ns_ = 0;
  bool posed_ = false;
};

}  // namespace duloc::monitor
