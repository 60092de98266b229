// Synthesises the IMU stream of one vehicle from its trajectory: ideal readings plus the
// rig's noise model (white noise, bias random walk, initial bias, saturation) and optional
// driver faults (dropouts, stamp jitter). Deterministic for a seed.
//
// Noise per axis at sample period dt = 1 / ImuNoise::rate_hz:
//   white:  N(0, density / sqrt(dt)),  bias:  b(k+1) = b(k) + N(0, random_walk * sqrt(dt)),
//   b(0) ~ N(0, initial_bias_sigma).
// Saturation: each axis of the reading is clipped to +-range (gyro_range, accel_range); the
// number of clipped samples is counted (saturatedCount), the sample itself carries no flag.
// With ImuSimulatorParams::errors set (the `imu` realism source), the bias random walk and
// initial bias above give way to the datasheet error model of imu_error_model.hpp (bias
// instability, random walk, turn-on bias, scale factor, misalignment, drive vibration); the white
// noise stays the rig's densities. Without it the model above is exactly today's.
// Faults only change what is emitted, not the noise: the noise, bias and jitter streams advance
// for every nominal sample, so a dropout removes exactly its samples and leaves the others as
// they were without it.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "duloc/common/sensor_data.hpp"
#include "duloc/common/time.hpp"
#include "duloc/sim/motion/imu_error_model.hpp"
#include "duloc/sim/motion/vehicle_trajectory.hpp"
#include "duloc/sim/vehicle_rig.hpp"

namespace duloc::sim {

struct ImuDropout {
  double start_s = 0.0;     ///< [s] of trajectory time
  double duration_s = 0.0;  ///< samples of nominal time in [start, start + duration) are lost [s]
};

struct ImuFaults {
  std::vector<ImuDropout> dropouts;
  /// Gaussian error of each stamp [s]. The reading is taken at the nominal time; only the stamp
  /// is off, so stamps can run backwards or repeat, as with a real driver's host clock.
  double stamp_jitter_sigma_s = 0.0;
  std::int64_t stamp_resolution_ns = 1;  ///< stamps are rounded to a multiple of this [ns]
};

struct ImuSimulatorParams {
  Eigen::Vector3d gravity_map = Eigen::Vector3d(0.0, 0.0, -9.80665);  ///< [m/s^2]
  ImuFaults faults;
  std::optional<ImuErrorModel>
      errors;  ///< nullopt: white noise, bias random walk, initial bias only
};

class ImuSimulator {
 public:
  /// Samples at nominal times k / rig.imu.rate_hz in [0, duration], stamped t0_ns + time.
  /// Keeps a pointer to `trajectory`, which must outlive the simulator. Throws
  /// std::invalid_argument for a non-positive rate, negative densities, or bad faults.
  ImuSimulator(const VehicleTrajectory& trajectory, const VehicleRig& rig,
               const ImuSimulatorParams& params, std::uint64_t seed, StampNs t0_ns);
  ImuSimulator(VehicleTrajectory&& trajectory, const VehicleRig&, const ImuSimulatorParams&,
               std::uint64_t, StampNs) = delete;

  /// The samples of nominal time before t_end_s not yet emitted, in emission order.
  std::vector<ImuSample> generateUntil(double t_end_s);
  /// All remaining samples up to the end of the trajectory.
  std::vector<ImuSample> generateAll();

  std::size_t saturatedCount() const { return saturated_; }
  /// True biases now (after the samples generated so far) [rad/s], [m/s^2].
  Eigen::Vector3d gyroBias() const { return errors_ ? errors_->gyroBias() : gyro_bias_; }
  Eigen::Vector3d accelBias() const { return errors_ ? errors_->accelBias() : accel_bias_; }
  /// The drawn scale factors, misalignment and turn-on biases; nullptr without an error model.
  const ImuDrawnErrors* drawnErrors() const { return errors_ ? &errors_->drawn() : nullptr; }

 private:
  Eigen::Vector3d gaussian3(std::mt19937_64& rng, double sigma);
  bool droppedOut(double t) const;
  StampNs stampOf(double t);
  ImuSample reading(double t);

  const VehicleTrajectory* trajectory_;
  Eigen::Isometry3d T_lidar_imu_;
  ImuNoise noise_;
  ImuSimulatorParams params_;
  StampNs t0_ns_;
  double period_s_;
  std::int64_t next_index_ = 0;
  std::mt19937_64 noise_rng_;
  std::mt19937_64 bias_rng_;
  std::mt19937_64 stamp_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
  std::size_t saturated_ = 0;
  std::unique_ptr<ImuErrorProcess> errors_;
};

}  // namespace duloc::sim
