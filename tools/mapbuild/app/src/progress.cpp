// Throttled progress logging.
#include "duloc/mapbuild/progress.hpp"

#include <algorithm>

namespace duloc::mapbuild {

ProgressMeter::ProgressMeter(Logger logger, std::string stage, std::size_t total, double period_s)
    : logger_(std::move(logger)),
      stage_(std::move(stage)),
      total_(total),
      period_s_(period_s),
      start_(Clock::now()),
      last_(start_) {}

double ProgressMeter::elapsed() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

void ProgressMeter::tick() {
  ++done_;
  const auto now = Clock::now();
  if (std::chrono::duration<double>(now - last_).count() < period_s_) return;
  last_ = now;
  const double seconds = elapsed();
  const double share = total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 0.0;
  const double eta = share > 0.0 ? seconds * (1.0 - std::min(share, 1.0)) / share : 0.0;
  logger_.info("{}: {}/{} sweeps ({:.0f} %), {:.1f} s, {:.1f} sweeps/s, ETA {:.0f} s", stage_,
               done_, total_, 100.0 * share, seconds, static_cast<double>(done_) / seconds, eta);
}

double ProgressMeter::finish() {
  const double seconds = elapsed();
  logger_.info("{}: {} sweeps in {:.1f} s ({:.1f} sweeps/s)", stage_, done_, seconds,
               seconds > 0.0 ? static_cast<double>(done_) / seconds : 0.0);
  return seconds;
}

}  // namespace duloc::mapbuild
