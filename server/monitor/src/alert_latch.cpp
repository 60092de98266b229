// The raise/clear state machine (see alert_latch.hpp).
#include "duloc/monitor/alert_latch.hpp"

#include <string>

#include "param_check.hpp"

namespace duloc::monitor {

void validate(const LatchParams& params, const char* what) {
  const std::string prefix(what);
  detail::requireNonNegative(params.raise_hold_s, prefix + ".raise_hold_s");
  detail::requireNonNegative(params.clear_hold_s, prefix + ".clear_hold_s");
  detail::requireNonNegative(params.min_active_s, prefix + ".min_active_s");
}

LatchEvent AlertLatch::observe(bool bad, bool good, StampNs now_ns, const LatchParams& params) {
  if (bad) {
    good_since_.reset();
    if (!bad_since_) bad_since_ = now_ns;
    if (!active_ && now_ns - *bad_since_ >= fromSeconds(params.raise_hold_s)) {
      return raiseNow(now_ns);
    }
    return LatchEvent::kNone;
  }
  bad_since_.reset();
  if (!good) {
    good_since_.reset();
    return LatchEvent::kNone;
  }
  if (!good_since_) good_since_ = now_ns;
  if (active_ && now_ns - *good_since_ >= fromSeconds(params.clear_hold_s) &&
      now_ns - raised_ns_ >= fromSeconds(params.min_active_s)) {
    return clearNow();
  }
  return LatchEvent::kNone;
}

LatchEvent AlertLatch::raiseNow(StampNs now_ns) {
  good_since_.reset();
  if (active_) return LatchEvent::kNone;
  active_ = true;
  raised_ns_ = now_ns;
  return LatchEvent::kRaised;
}

LatchEvent AlertLatch::clearNow() {
  bad_since_.reset();
  good_since_.reset();
  if (!active_) return LatchEvent::kNone;
  active_ = false;
  return LatchEvent::kCleared;
}

}  // namespace duloc::monitor
