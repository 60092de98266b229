// A sensor source replayed against the steady clock: each frame is handed out when its arrival
// time (sensor clock: an IMU sample's stamp, a sweep's last point) is due, at `rate` times real
// time (0: as fast as possible). Keeps the mapping sensor time -> steady clock, so the agent can
// tell how late a pose is. stop() from any thread ends a wait at once.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

#include "duloc/common/sensor_data.hpp"

namespace duloc::agent {

/// When a frame reaches the vehicle: an IMU sample at its stamp, a sweep at its last point.
StampNs arrivalStamp(const SensorFrame& frame);

class PacedSource {
 public:
  using Clock = std::chrono::steady_clock;

  /// `source` must outlive this object; `rate` >= 0 (throws std::invalid_argument otherwise).
  PacedSource(SensorSource& source, double rate);

  /// The next frame once due; nullopt at the end of the stream or after stop().
  std::optional<SensorFrame> next();
  /// Frames already read (before the clock starts, e.g. while waiting for tiles) are due at
  /// once; the clock is anchored on the first frame that next() returns after this call.
  void restartClock() { anchored_ = false; }
  void stop();
  bool stopped() const { return stopped_; }

  /// The steady time at which sensor time `stamp` is due (anchor + (stamp - anchor) / rate);
  /// `now` when rate is 0 or before the clock starts.
  Clock::time_point dueTime(StampNs stamp) const;
  double rate() const { return rate_; }

 private:
  SensorSource& source_;
  double rate_;
  bool anchored_ = false;
  StampNs anchor_stamp_ = 0;
  Clock::time_point anchor_time_;
  std::atomic<bool> stopped_{false};
  std::mutex mutex_;
  std::condition_variable cv_;
};

}  // namespace duloc::agent
