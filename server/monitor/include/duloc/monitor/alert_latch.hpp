// The raise/clear state machine every rule shares: an alert is raised once its raise condition
// has held over observations spanning raise_hold_s, and cleared once its clear condition has held
// over clear_hold_s and the alert has been up for min_active_s. Raise and clear conditions come
// from different thresholds (hysteresis): between them neither timer runs. Observations are the
// samples themselves, so "held for 0.5 s" on a 1 Hz signal means two reports in a row.
#pragma once

#include <optional>

#include "duloc/common/time.hpp"
#include "duloc/monitor/alert.hpp"

namespace duloc::monitor {

struct LatchParams {
  double raise_hold_s = 0.5;  ///< [s] the raise condition must hold this long (0: at once)
  double clear_hold_s = 3.0;  ///< [s] the clear condition must hold this long (0: at once)
  double min_active_s = 5.0;  ///< [s] an alert stays up at least this long
};

/// Throws std::invalid_argument naming `what` for a negative or non-finite field.
void validate(const LatchParams& params, const char* what);

class AlertLatch {
 public:
  /// One observation at `now_ns`: `bad` (raise condition met) or `good` (clear condition met);
  /// neither: inside the hysteresis band, both timers restart.
  LatchEvent observe(bool bad, bool good, StampNs now_ns, const LatchParams& params);
  /// Raises at once, whatever the hold (evidence strong enough on its own, e.g. a pose jump).
  LatchEvent raiseNow(StampNs now_ns);
  /// Clears at once (the subject went away or the cause was removed).
  LatchEvent clearNow();

  bool active() const { return active_; }
  StampNs raisedNs() const { return raised_ns_; }

 private:
  bool active_ = false;
  StampNs raised_ns_ = 0;
  std::optional<StampNs> bad_since_;
  std::optional<StampNs> good_since_;
};

}  // namespace duloc::monitor
