// The error of a good RTK-INS in a container port, for the survey's /ins/odom and for the drive
// bags' RTK reference (reference_rtk.tum): a few centimetres, correlated over minutes, worse and
// with outages next to stacks and cranes, on a datum a few centimetres off. Figures: the
// tools/sim/motion README.
#pragma once

#include <cstdint>
#include <memory>

#include "duloc/sim/motion/ins_error_model.hpp"

namespace duloc::sim {

struct RtkInsParams {
  double horizontal_sigma_m = 0.03;  ///< per horizontal axis, open sky, stationary 1 sigma [m]
  double vertical_sigma_m = 0.06;    ///< open sky, stationary 1 sigma [m]
  double attitude_sigma_rad = 0.05 * kRadPerDeg;  ///< per axis [rad]
  double correlation_time_s = 120.0;  ///< first-order Gauss-Markov time constant per axis [s]
  double structure_range_m = 10.0;  ///< multipath and shading within this of stacks and cranes [m]
  double structure_factor = 2.0;  ///< position error scale at a structure (1 at structure_range_m)
  double datum_horizontal_sigma_m = 0.02;  ///< constant offset per survey, per horizontal axis [m]
  double datum_vertical_sigma_m = 0.03;    ///< constant vertical offset per survey [m]
  double outage_rate_hz = 0.0;  ///< fix losses per second spent within structure_range_m [1/s]
  double outage_min_s = 2.0;    ///< shortest fix loss [s]
  double outage_max_s = 8.0;    ///< longest fix loss [s]
  std::uint64_t seed = 1;       ///< same seed: same datum, error and outages

  /// Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
};

/// The reference RTK of the drive bags: the same receiver class, with fix losses near structures.
RtkInsParams rtkReferenceParams(std::uint64_t seed);

class RtkIns final : public InsErrorModel {
 public:
  explicit RtkIns(const RtkInsParams& params);
  ~RtkIns() override;
  StampedPose measure(const StampedPose& T_map_imu_true, double structure_distance_m) override;
  bool hasFix() const override { return fix_; }
  std::array<double, 6> reportedSigma() const override;
  /// The survey's constant datum offset in `map` [m].
  Eigen::Vector3d datumOffset() const;
  /// Position error scale at a horizontal distance from the nearest structure (1 ..
  /// structure_factor).
  double structureScale(double structure_distance_m) const;

 private:
  class Process;
  RtkInsParams params_;
  std::unique_ptr<Process> process_;
  bool fix_ = true;
};

}  // namespace duloc::sim
