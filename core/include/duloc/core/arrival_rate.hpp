// A sensor's rate counted from the arrival stamps of its samples over a sliding window of sensor
// time: what the health rules call the LiDAR and IMU rates.
#pragma once

#include <deque>

#include "duloc/common/time.hpp"

namespace duloc::core {

/// [Hz] both sensors' rates at one instant.
struct SensorRates {
  double imu_hz = 0.0;
  double lidar_hz = 0.0;
};

class ArrivalRate {
 public:
  /// `window_s` [s] of sensor time; throws std::invalid_argument unless finite and > 0.
  explicit ArrivalRate(double window_s);

  /// One sample arrived (stamps non-decreasing).
  void add(StampNs arrival);
  /// [Hz] samples that arrived in the window ending at `now` (before a whole window has passed
  /// since the first sample: intervals over the time since it); 0 before any sample.
  double hz(StampNs now) const;

 private:
  double window_s_;
  std::deque<StampNs> arrivals_;
  StampNs first_ = -1;
};

}  // namespace duloc::core
