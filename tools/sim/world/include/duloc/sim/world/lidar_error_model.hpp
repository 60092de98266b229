// The VLP-16 as its datasheet and calibration reports describe it, beyond the ideal beam model:
// per-laser elevation, azimuth and range offsets (the driver reports the datasheet angles and the
// raw range), range noise growing with range and incidence, mixed pixels at depth edges from the
// beam's divergence, and dropouts on dark or grazing surfaces. Figures and sources:
// tools/sim/REALISM.md, "lidar".
//
//   sigma_r = (a + b r) / max(cos(incidence), c)                                    [Eq. L1]
//   signal  = reflectivity * cos(incidence) * (r_ref / r)^2, r_ref = 100 m           [Eq. L2]
//   p_return = clamp((signal / s_min - (1 - w)) / (2 w), 0, 1); 0 below grazing_cos_min
//   mixed pixel: where the neighbouring firing of the same laser (0.2 deg away at 10 Hz) ranges
//   more than `mixed_pixel_threshold_m` apart, the edge lies in the beam's footprint with
//   probability p = (divergence / 2) / spacing; the range then moves towards the neighbour's by
//   a share w ~ U(0, 1/2)                                                            [Eq. L3]
#pragma once

#include <array>
#include <cstdint>

#include "duloc/common/angles.hpp"
#include "duloc/sim/world/vlp16.hpp"

namespace duloc::sim {

struct LidarErrorModel {
  double elevation_offset_sigma_rad = degToRad(0.15);  ///< [rad] per laser, 1 sigma
  double azimuth_offset_sigma_rad = degToRad(0.10);    ///< [rad] per laser, 1 sigma
  double range_offset_sigma_m = 0.015;                 ///< [m] per laser, 1 sigma
  double range_sigma_a_m = 0.012;                      ///< a of Eq. L1 [m]
  double range_sigma_b = 2.0e-4;                       ///< b of Eq. L1 [m/m]
  double min_cos_incidence = 0.25;                     ///< c of Eq. L1 [-]
  double beam_divergence_rad = 3.0e-3;                 ///< full horizontal divergence [rad]
  double mixed_pixel_threshold_m = 0.3;                ///< depth step that mixes [m]
  double signal_min = 0.05;                            ///< s_min of Eq. L2 [-]
  double signal_soft_width = 0.5;  ///< w: relative width of the detection edge [-]
  double grazing_cos_min = 0.035;  ///< no return beyond ~88 deg incidence [-]

  /// Throws std::invalid_argument naming the field for a value out of range.
  void validate() const;
};

/// One laser's calibration error: what the true beam differs from the datasheet by.
struct LaserCalibration {
  double elevation_offset_rad = 0.0;  ///< [rad] true elevation - datasheet elevation
  double azimuth_offset_rad = 0.0;    ///< [rad] true azimuth - reported azimuth (clockwise)
  double range_offset_m = 0.0;        ///< [m] reported range - true range (before noise)
};
using HeadLaserCalibration =
    std::array<LaserCalibration, vlp16::kLasers>;  ///< by laser id (firing order)

/// Per-laser offsets of one head, deterministic for `seed`.
HeadLaserCalibration drawLaserCalibration(const LidarErrorModel& model, std::uint64_t seed);

/// Eq. L1 [m].
inline double rangeSigma(const LidarErrorModel& m, double range, double cos_incidence) {
  const double c = cos_incidence > m.min_cos_incidence ? cos_incidence : m.min_cos_incidence;
  return (m.range_sigma_a_m + m.range_sigma_b * range) / c;
}

/// Probability of a return (Eq. L2) for a surface of `reflectivity` (0..1).
double returnProbability(const LidarErrorModel& m, double reflectivity, double cos_incidence,
                         double range);

/// Probability that a depth edge between two neighbouring firings lies within the beam's
/// footprint (Eq. L3), for firings `spacing_rad` apart.
double mixedPixelProbability(const LidarErrorModel& m, double spacing_rad);

}  // namespace duloc::sim
