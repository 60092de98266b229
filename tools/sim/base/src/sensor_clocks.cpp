// Head clock offsets and drifts drawn per vehicle (Eq. C1 in the header).
#include "duloc/sim/sensor_clocks.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "duloc/sim/require_finite.hpp"

namespace duloc::sim {

void ClockTolerance::validate() const {
  requireNonNegative(head_offset_sigma_s, "ClockTolerance.head_offset_sigma_s");
  requireNonNegative(head_drift_sigma, "ClockTolerance.head_drift_sigma");
  requireNonNegative(imu_jitter_sigma_s, "ClockTolerance.imu_jitter_sigma_s");
}

StampNs HeadClock::stamp(StampNs t_imu, StampNs start) const {
  const double elapsed = toSeconds(t_imu - start);
  return t_imu + fromSeconds(offset_s + drift * elapsed);
}

VehicleClocks drawVehicleClocks(const ClockTolerance& tolerance, std::uint64_t seed) {
  tolerance.validate();
  std::mt19937_64 rng(seed ^ 0xc10c5ULL);
  std::normal_distribution<double> normal(0.0, 1.0);
  VehicleClocks clocks;
  for (HeadClock& head : clocks.heads) {
    const double offset = normal(rng);
    const double drift = normal(rng);
    head.offset_s = tolerance.head_offset_sigma_s * offset;
    head.drift = tolerance.head_drift_sigma * drift;
  }
  clocks.imu_jitter_sigma_s = tolerance.imu_jitter_sigma_s;
  return clocks;
}

}  // namespace duloc::sim
