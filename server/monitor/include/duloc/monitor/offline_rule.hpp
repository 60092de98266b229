// OFFLINE: no pose or health report from a vehicle for `after_s`. Raised by the periodic tick,
// cleared by the next report. A busy host must not raise it on a healthy vehicle: a vehicle whose
// DDS writer is alive (its agent's heartbeat asserts liveliness apart from the estimator) is
// OFFLINE only after `alive_hold_s` (alive but not publishing: a stuck estimator); otherwise
// silence counts in two clocks, the monitor's (wall time since the last report) and the fleet's
// sensor time (how far the other vehicles' own stamps moved since this vehicle's last report).
// When no other vehicle's sensor time moved on (a host or network that is late, not one vehicle
// that stopped) the rule waits `fleet_hold_s` longer; a vehicle still starting (no pose yet) is
// given `startup_grace_s`. Details: server/monitor/README.md, "OFFLINE".
#pragma once

#include <deque>
#include <string>
#include <utility>

#include "duloc/monitor/alert_latch.hpp"
#include "duloc/monitor/reports.hpp"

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
  /// [s] extra wall time before OFFLINE when no other vehicle's sensor time has moved after_s
  /// since this vehicle's last report (the samples of everyone are late, or everyone stopped).
  double fleet_hold_s = 2.0;
  /// [s] silence that raises OFFLINE while the vehicle's DDS writer is alive (its liveliness
  /// asserted within the lease): the process runs, but its estimator or publisher is stuck.
  double alive_hold_s = 5.0;
};

void validate(const OfflineParams& params);

class OfflineRule {
 public:
  explicit OfflineRule(const OfflineParams& params) : params_(params) {}

  /// A pose (`is_pose`) or health report received at `now_ns`, stamped `stamp_ns` (sensor clock).
  RuleOutcome onReport(StampNs now_ns, StampNs stamp_ns, bool is_pose);
  /// `lag_s`: how far the other vehicles' sensor time moved since this one's last report (the
  /// most any of them moved: otherVehicle.advanceSince(lastReportNs())).
  RuleOutcome tick(StampNs now_ns, double lag_s, WriterLiveliness liveliness);

  /// [s] of wall time since the last report (0 before the first).
  double silentS(StampNs now_ns) const;
  /// [s] how far this vehicle's own stamps moved since the monitor's `wall_ns` (recent past):
  /// from its last report at or before then, or from its first one kept after then.
  double advanceSince(StampNs wall_ns) const;

  bool active() const { return latch_.active(); }
  /// Reported, and not OFFLINE.
  bool online() const { return last_report_ns_ != 0 && !latch_.active(); }
  StampNs lastReportNs() const { return last_report_ns_; }
  /// Sensor stamp of the last report (0 before the first).
  StampNs lastStampNs() const { return recent_.empty() ? 0 : recent_.back().second; }
  bool starting() const { return !posed_; }

 private:
  /// Whether a silence of `silent_s` wall seconds, the others' sensor time having moved `lag_s`
  /// since, is OFFLINE.
  bool silentTooLong(StampNs now_ns, double silent_s, double lag_s,
                     WriterLiveliness liveliness) const;
  std::string raiseMessage(StampNs now_ns, double silent_s, double lag_s,
                           WriterLiveliness liveliness) const;

  OfflineParams params_;
  AlertLatch latch_;
  StampNs first_report_ns_ = 0;
  StampNs last_report_ns_ = 0;
  /// (monitor clock, sensor stamp) of the reports of the last after_s + fleet_hold_s + 1 s, oldest
  /// first: the others' silences are measured against them. The latest stamp, not the largest,
  /// is the vehicle's: a restarted vehicle starts over.
  std::deque<std::pair<StampNs, StampNs>> recent_;
  bool posed_ = false;
};

}  // namespace duloc::monitor
