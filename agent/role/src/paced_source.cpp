// Replay at the recorded rate (see paced_source.hpp).
#include "duloc/agent/paced_source.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace duloc::agent {

StampNs arrivalStamp(const SensorFrame& frame) {
  if (const auto* sweep = std::get_if<LidarSweep>(&frame)) {
    float end = 0.0F;
    for (const LidarPoint& p : sweep->points)
      end = std::isfinite(p.time) ? std::max(end, p.time) : end;
    return sweep->stamp + fromSeconds(end);
  }
  return frameStamp(frame);
}

PacedSource::PacedSource(SensorSource& source, double rate) : source_(source), rate_(rate) {
  if (!(rate >= 0.0) || !std::isfinite(rate)) {
    throw std::invalid_argument("replay rate must be >= 0 (0: as fast as possible)");
  }
}

void PacedSource::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
  }
  cv_.notify_all();
}

PacedSource::Clock::time_point PacedSource::dueTime(StampNs stamp) const {
  if (rate_ == 0.0 || !anchored_) return Clock::now();
  const double seconds = toSeconds(stamp - anchor_stamp_) / rate_;
  return anchor_time_ + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(std::max(0.0, seconds)));
}

std::optional<SensorFrame> PacedSource::next() {
  if (stopped_) return std::nullopt;
  std::optional<SensorFrame> frame = source_.next();
  if (!frame || rate_ == 0.0) return frame;
  const StampNs arrival = arrivalStamp(*frame);
  if (!anchored_) {
    anchored_ = true;
    anchor_stamp_ = arrival;
    anchor_time_ = Clock::now();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_until(lock, dueTime(arrival), [this] { return stopped_.load(); });
  if (stopped_) return std::nullopt;
  return frame;
}

}  // namespace duloc::agent
