// SENSOR_FAULT from the reported sensor rates (see sensor_fault_rule.hpp).
#include "duloc/monitor/sensor_fault_rule.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "param_check.hpp"

namespace duloc::monitor {

namespace {

double relativeDeparture(double rate_hz, double nominal_hz) {
  return std::abs(rate_hz - nominal_hz) / nominal_hz;
}

}  // namespace

void validate(const SensorFaultParams& p) {
  if (!(p.imu_nominal_hz > 0.0)) throw std::invalid_argument("sensor_fault.imu_nominal_hz: > 0");
  if (!(p.lidar_nominal_hz > 0.0)) {
    throw std::invalid_argument("sensor_fault.lidar_nominal_hz: > 0");
  }
  detail::requireOrdered(p.clear_tolerance, p.raise_tolerance, "sensor_fault.tolerance");
  detail::requireNonNegative(p.clear_tolerance, "sensor_fault.clear_tolerance");
  validate(p.latch, "sensor_fault.latch");
}

RuleOutcome SensorFaultRule::onHealth(const HealthReport& h, StampNs now_ns) {
  const double imu_off = relativeDeparture(h.imu_rate_hz, params_.imu_nominal_hz);
  const double lidar_off = relativeDeparture(h.lidar_rate_hz, params_.lidar_nominal_hz);
  const bool bad = imu_off > params_.raise_tolerance || lidar_off > params_.raise_tolerance;
  const bool good = imu_off < params_.clear_tolerance && lidar_off < params_.clear_tolerance;
  RuleOutcome out;
  const bool imu_worse = imu_off >= lidar_off;
  out.value = imu_worse ? h.imu_rate_hz : h.lidar_rate_hz;
  out.event = latch_.observe(bad, good, now_ns, params_.latch);
  if (out.event == LatchEvent::kRaised) {
    out.message =
        fmt::format("{} rate {:.1f} Hz, nominal {:.1f} Hz (IMU {:.1f} Hz, LiDAR {:.1f} Hz)",
                    imu_worse ? "IMU" : "LiDAR", out.value,
                    imu_worse ? params_.imu_nominal_hz : params_.lidar_nominal_hz, h.imu_rate_hz,
                    h.lidar_rate_hz);
  } else if (out.event == LatchEvent::kCleared) {
    out.message =
        fmt::format("cleared: IMU {:.1f} Hz, LiDAR {:.1f} Hz", h.imu_rate_hz, h.lidar_rate_hz);
  }
  return out;
}

}  // namespace duloc::monitor
