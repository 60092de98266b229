// Shared checks of parameter fields (internal to the monitor core).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace duloc::monitor::detail {

/// Throws std::invalid_argument "<what>: must be >= 0 and finite (got <value>)".
inline void requireNonNegative(double value, const std::string& what) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(what + ": must be >= 0 and finite (got " + std::to_string(value) +
                                ")");
  }
}

/// Throws unless low <= high (hysteresis thresholds in the right order).
inline void requireOrdered(double low, double high, const std::string& what) {
  if (!(low <= high)) {
    throw std::invalid_argument(what + ": clear threshold " + std::to_string(low) +
                                " above raise threshold " + std::to_string(high));
  }
}

}  // namespace duloc::monitor::detail
