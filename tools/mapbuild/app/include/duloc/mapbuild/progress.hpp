// Progress lines of a long pass ("carving: 340/1440 sweeps (24 %), 12.3 s, ETA 38 s"), at most
// one every `period_s`, so a survey of an hour shows it is alive without flooding the log.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

#include "duloc/common/logger.hpp"

namespace duloc::mapbuild {

class ProgressMeter {
 public:
  ProgressMeter(Logger logger, std::string stage, std::size_t total, double period_s = 2.0);
  void tick();
  /// Logs the final line and returns the elapsed time [s].
  double finish();

 private:
  using Clock = std::chrono::steady_clock;
  double elapsed() const;

  Logger logger_;
  std::string stage_;
  std::size_t total_ = 0;
  std::size_t done_ = 0;
  double period_s_ = 2.0;
  Clock::time_point start_;
  Clock::time_point last_;
};

}  // namespace duloc::mapbuild
