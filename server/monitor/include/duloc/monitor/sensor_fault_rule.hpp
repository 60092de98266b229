// SENSOR_FAULT: the IMU or LiDAR rate a vehicle reports is off its nominal rate (the simulator's
// rig: IMU 100 Hz, two VLP-16 heads fused at 10 Hz) by more than a tolerance, held.
#pragma once

#include "duloc/monitor/latched_rule.hpp"
#include "duloc/monitor/reports.hpp"

namespace duloc::monitor {

struct SensorFaultParams {
  double imu_nominal_hz = 100.0;   ///< [Hz] tools/sim/base ImuNoise::rate_hz
  double lidar_nominal_hz = 10.0;  ///< [Hz] sweep rate
  double raise_tolerance = 0.20;   ///< relative departure that raises (20 %)
  double clear_tolerance = 0.10;   ///< relative departure below which it may clear
  LatchParams latch{1.5, 2.0, 3.0};
};

void validate(const SensorFaultParams& params);

class SensorFaultRule : public LatchedRule<SensorFaultParams> {
 public:
  using LatchedRule::LatchedRule;

  RuleOutcome onHealth(const HealthReport& health, StampNs now_ns);
};

}  // namespace duloc::monitor
