// Head clocks: drawn offsets and drifts have their sigma over many vehicles, and a head's stamp
// carries its offset at the start and its drift over the run (Eq. C1).
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/sim/sensor_clocks.hpp"

namespace duloc::sim {
namespace {

constexpr StampNs kStart = 1'767'225'600LL * kNsPerSecond;

TEST(SensorClocks, DrawnOffsetsAndDriftsHaveTheirSigma) {
  const ClockTolerance tolerance;
  constexpr int kVehicles = 5000;  // 10000 heads: sigma within ~0.7 %
  double offset = 0.0, drift = 0.0, offset_mean = 0.0;
  for (int v = 0; v < kVehicles; ++v) {
    const VehicleClocks clocks = drawVehicleClocks(tolerance, 50 + static_cast<std::uint64_t>(v));
    EXPECT_EQ(clocks.imu_jitter_sigma_s, tolerance.imu_jitter_sigma_s);
    for (const HeadClock& head : clocks.heads) {
      offset += head.offset_s * head.offset_s;
      drift += head.drift * head.drift;
      offset_mean += head.offset_s;
    }
  }
  const double n = 2.0 * kVehicles;
  EXPECT_NEAR(std::sqrt(offset / n), tolerance.head_offset_sigma_s,
              0.04 * tolerance.head_offset_sigma_s);
  EXPECT_NEAR(std::sqrt(drift / n), tolerance.head_drift_sigma, 0.04 * tolerance.head_drift_sigma);
  EXPECT_NEAR(offset_mean / n, 0.0, 4.0 * tolerance.head_offset_sigma_s / std::sqrt(n));
}

TEST(SensorClocks, StampCarriesOffsetAndDrift) {
  const HeadClock clock{0.004, 25e-6};
  EXPECT_EQ(clock.stamp(kStart, kStart), kStart + 4'000'000);
  // After 600 s the head is 4 ms + 600 s * 25 ppm = 19 ms ahead.
  const StampNs later = kStart + 600 * kNsPerSecond;
  EXPECT_EQ(clock.stamp(later, kStart), later + 19'000'000);
  const HeadClock perfect;
  EXPECT_EQ(perfect.stamp(later, kStart), later);
}

TEST(SensorClocks, RejectsNegativeSigma) {
  ClockTolerance bad;
  bad.head_drift_sigma = -1e-6;
  EXPECT_THROW(drawVehicleClocks(bad, 1), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::sim
