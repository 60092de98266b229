// Exact text form of nanosecond stamps, and the wall clock.
#include "duloc/common/time.hpp"

#include <fmt/format.h>

#include <chrono>

namespace duloc {

std::string formatSeconds(StampNs stamp) {
  const bool negative = stamp < 0;
  const auto magnitude = static_cast<unsigned long long>(negative ? -stamp : stamp);
  return fmt::format("{}{}.{:09d}", negative ? "-" : "", magnitude / 1'000'000'000ULL,
                     magnitude % 1'000'000'000ULL);
}

StampNs wallClockNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace duloc
