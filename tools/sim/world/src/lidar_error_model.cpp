// Per-laser offsets and the detection model of the realistic VLP-16.
#include "duloc/sim/world/lidar_error_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "duloc/sim/require_finite.hpp"
#include "seeded_random.hpp"

namespace duloc::sim {

void LidarErrorModel::validate() const {
  requireNonNegative(elevation_offset_sigma_rad, "LidarErrorModel.elevation_offset_sigma_rad");
  requireNonNegative(azimuth_offset_sigma_rad, "LidarErrorModel.azimuth_offset_sigma_rad");
  requireNonNegative(range_offset_sigma_m, "LidarErrorModel.range_offset_sigma_m");
  requireNonNegative(range_sigma_a_m, "LidarErrorModel.range_sigma_a_m");
  requireNonNegative(range_sigma_b, "LidarErrorModel.range_sigma_b");
  requireNonNegative(beam_divergence_rad, "LidarErrorModel.beam_divergence_rad");
  requireNonNegative(mixed_pixel_threshold_m, "LidarErrorModel.mixed_pixel_threshold_m");
  requireNonNegative(signal_min, "LidarErrorModel.signal_min");
  requireNonNegative(grazing_cos_min, "LidarErrorModel.grazing_cos_min");
  if (!(min_cos_incidence > 0.0 && min_cos_incidence <= 1.0)) {
    throw std::invalid_argument("LidarErrorModel.min_cos_incidence must be in (0, 1], got " +
                                std::to_string(min_cos_incidence));
  }
  if (!(signal_soft_width > 0.0 && signal_soft_width < 1.0)) {
    throw std::invalid_argument("LidarErrorModel.signal_soft_width must be in (0, 1), got " +
                                std::to_string(signal_soft_width));
  }
}

HeadLaserCalibration drawLaserCalibration(const LidarErrorModel& model, std::uint64_t seed) {
  model.validate();
  detail::Random random(detail::mixSeeds(seed, 0x1a5e7ULL));
  HeadLaserCalibration lasers{};
  for (LaserCalibration& laser : lasers) {
    laser.elevation_offset_rad = model.elevation_offset_sigma_rad * random.normal();
    laser.azimuth_offset_rad = model.azimuth_offset_sigma_rad * random.normal();
    laser.range_offset_m = model.range_offset_sigma_m * random.normal();
  }
  return lasers;
}

double returnProbability(const LidarErrorModel& m, double reflectivity, double cos_incidence,
                         double range) {
  if (cos_incidence < m.grazing_cos_min) return 0.0;
  if (m.signal_min <= 0.0) return 1.0;
  constexpr double kReferenceRange = 100.0;  // [m] the datasheet's range
  const double r = std::max(range, 1e-3);
  const double signal =
      reflectivity * cos_incidence * (kReferenceRange / r) * (kReferenceRange / r);
  const double w = m.signal_soft_width;
  return std::clamp((signal / m.signal_min - (1.0 - w)) / (2.0 * w), 0.0, 1.0);
}

double mixedPixelProbability(const LidarErrorModel& m, double spacing_rad) {
  if (!(spacing_rad > 0.0)) return 0.0;
  return std::min(1.0, 0.5 * m.beam_divergence_rad / spacing_rad);
}

}  // namespace duloc::sim
