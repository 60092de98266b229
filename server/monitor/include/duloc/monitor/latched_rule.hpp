// What every rule with one alert per subject shares: its parameters and the latch of that
// alert, whether the alert is up, and a clear at once (the model clears a vehicle's alerts when
// the vehicle goes away). A rule adds its observations (onHealth, onPose, ...).
#pragma once

#include "duloc/monitor/alert_latch.hpp"

namespace duloc::monitor {

template <typename Params>
class LatchedRule {
 public:
  explicit LatchedRule(const Params& params) : params_(params) {}

  bool active() const { return latch_.active(); }
  void clearNow() { latch_.clearNow(); }

 protected:
  Params params_;
  AlertLatch latch_;
};

}  // namespace duloc::monitor
