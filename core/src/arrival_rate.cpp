// Arrival rates over a sliding window (see arrival_rate.hpp).
#include "duloc/core/arrival_rate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace duloc::core {

ArrivalRate::ArrivalRate(double window_s) : window_s_(window_s) {
  if (!(window_s > 0.0) || !std::isfinite(window_s)) {
    throw std::invalid_argument("rate window must be finite and > 0 [s]");
  }
}

void ArrivalRate::add(StampNs arrival) {
  if (first_ < 0) first_ = arrival;
  arrivals_.push_back(arrival);
  const StampNs start = arrival - fromSeconds(window_s_);
  while (!arrivals_.empty() && arrivals_.front() <= start) arrivals_.pop_front();
}

double ArrivalRate::hz(StampNs now) const {
  const StampNs start = now - fromSeconds(window_s_);
  const auto n = std::count_if(arrivals_.begin(), arrivals_.end(),
                               [&](StampNs s) { return s > start && s <= now; });
  const double since_first = toSeconds(now - first_);
  if (first_ < 0 || since_first <= 0.0) return 0.0;
  // Within the first window: the intervals seen so far, not a window still half empty.
  if (since_first < window_s_) return static_cast<double>(n - 1) / since_first;
  return static_cast<double>(n) / window_s_;
}

}  // namespace duloc::core
