// The ideal survey INS: ground truth plus a smooth, bounded, seeded pose error, standing in for
// the paper's FAST-LIO2 + high-precision INS survey trajectory (the `ideal` world's survey).
#pragma once

#include <cstdint>
#include <memory>

#include "duloc/common/trajectory.hpp"
#include "duloc/sim/motion/ins_error_model.hpp"

namespace duloc::sim {

/// The error is a second-order Gauss-Markov process per axis (white noise low-pass filtered
/// twice with time constant `correlation_time_s`): it wanders like a random walk over seconds
/// but stays bounded with the given standard deviation, and is smooth between 50 Hz poses.
struct InsNoiseParams {
  double position_sigma_m = 0.015;             ///< per axis, stationary [m]
  double angle_sigma_rad = 0.05 * kRadPerDeg;  ///< per axis, stationary [rad] (0.05 deg)
  double correlation_time_s = 5.0;             ///< [s]
  std::uint64_t seed = 1;                      ///< same seed: same error sequence

  /// Throws std::invalid_argument naming the field if a value is negative or not finite.
  void validate() const;
};

/// The ideal INS pose by pose: position + dp_map, orientation Exp(dtheta_map) * R_map_imu.
class IdealIns final : public InsErrorModel {
 public:
  explicit IdealIns(const InsNoiseParams& params);
  ~IdealIns() override;
  StampedPose measure(const StampedPose& T_map_imu_true,
                      double structure_distance_m = 0.0) override;
  std::array<double, 6> reportedSigma() const override;

 private:
  class Process;
  InsNoiseParams params_;
  std::unique_ptr<Process> process_;
  bool started_ = false;
  StampNs previous_ = 0;
};

/// T_map_imu with the ideal INS error applied. Zero sigmas return the input unchanged.
Trajectory addInsNoise(const Trajectory& T_map_imu, const InsNoiseParams& params);

}  // namespace duloc::sim
