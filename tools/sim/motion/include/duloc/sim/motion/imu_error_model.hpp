// The sensor errors of an industrial MEMS IMU beyond white noise, as its datasheet gives them:
// bias instability (first-order Gauss-Markov), bias random walk, turn-on bias, scale factor,
// axis misalignment, and the vibration a driving vehicle adds. Class: Analog Devices ADIS16470
// (figures and sources: tools/sim/REALISM.md, "imu").
//
// Per triad (gyro or accelerometer), with x the true reading in the imu frame [Eq. I1]:
//   y = M (x + v(speed)) + b_on + b_gm + b_rw          (white noise is added by ImuSimulator)
//   M = I + diag(s) + N,  s ~ N(0, scale_sigma^2),  N off-diagonal ~ N(0, misalignment_sigma^2)
//   b_on ~ N(0, turn_on_sigma^2)                        constant for the run
//   b_gm(k+1) = phi b_gm(k) + sigma_gm sqrt(1 - phi^2) w,  phi = exp(-dt / tau), b_gm(0) ~ N(0,
//   sigma_gm^2) b_rw(k+1) = b_rw(k) + random_walk sqrt(dt) w,  b_rw(0) = 0 v: band-limited
//   (2nd-order resonator on white noise), rms = rms_per_speed * |v_map|
// sigma_gm = bias_instability / 0.6164: the Allan deviation of a Gauss-Markov process peaks at
// 0.6164 sigma_gm near 1.89 tau, so the plateau sits at the datasheet's in-run bias stability.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <random>

#include "duloc/sim/vehicle_rig.hpp"

namespace duloc::sim {

/// One triad's error figures (1 sigma per axis unless noted).
struct ImuTriadErrorModel {
  double bias_instability =
      0.0;  ///< datasheet in-run bias stability (Allan minimum) [rad/s] or [m/s^2]
  double bias_correlation_time_s = 300.0;  ///< Gauss-Markov time constant tau [s]
  double bias_random_walk = 0.0;           ///< [rad/s^2/sqrt(Hz)] or [m/s^3/sqrt(Hz)]
  double turn_on_bias_sigma = 0.0;         ///< [rad/s] or [m/s^2]
  double scale_sigma = 0.0;                ///< scale factor error [-]
  double misalignment_sigma = 0.0;         ///< each off-diagonal element of M [rad]
  double vibration_rms_per_speed =
      0.0;  ///< vibration rms per speed [rad/s / (m/s)] or [m/s^2 / (m/s)]
};

struct ImuErrorModel {
  ImuTriadErrorModel gyro;
  ImuTriadErrorModel accel;
  double vibration_centre_hz = 20.0;     ///< centre of the vibration band [Hz]
  double vibration_bandwidth_hz = 20.0;  ///< -3 dB width of the band [Hz]

  /// Throws std::invalid_argument naming the field for a negative or non-finite figure, a
  /// non-positive correlation time, or a band outside (0, rate / 2).
  void validate(double rate_hz) const;
};

/// The ADIS16470 class: datasheet bias stability, assumed calibration residuals and vibration.
ImuErrorModel adis16470ErrorModel();
/// What the user writes into vehicle.yaml from the ADIS16470 datasheet: white-noise densities,
/// ranges, a bias random walk and a turn-on bias sigma from the datasheet's bias figures.
ImuNoise adis16470Datasheet(double rate_hz = 100.0);

/// The values one IMU drew (truth, for world.json).
struct ImuTriadErrors {
  Eigen::Matrix3d scale_misalignment = Eigen::Matrix3d::Identity();  ///< M
  Eigen::Vector3d turn_on_bias = Eigen::Vector3d::Zero();
};
struct ImuDrawnErrors {
  ImuTriadErrors gyro;
  ImuTriadErrors accel;
};

/// The error state of one IMU, stepped once per sample. Deterministic for a seed.
class ImuErrorProcess {
 public:
  /// Throws std::invalid_argument as ImuErrorModel::validate.
  ImuErrorProcess(const ImuErrorModel& model, double rate_hz, std::uint64_t seed);

  const ImuDrawnErrors& drawn() const { return drawn_; }
  /// The reading of this sample from the true one (white noise excluded) at `speed_mps`; then
  /// advances the biases and the vibration by one sample.
  void apply(Eigen::Vector3d& angular_velocity, Eigen::Vector3d& linear_acceleration,
             double speed_mps);
  /// The bias of the next sample: b_on + b_gm + b_rw [rad/s], [m/s^2].
  Eigen::Vector3d gyroBias() const;
  Eigen::Vector3d accelBias() const;

 private:
  struct Triad {
    Eigen::Vector3d gauss_markov = Eigen::Vector3d::Zero();
    Eigen::Vector3d random_walk = Eigen::Vector3d::Zero();
    std::array<Eigen::Vector2d, 3> resonator{};  ///< y(k-1), y(k-2) per axis
  };
  Eigen::Vector3d gaussian3(double sigma);
  void initTriad(const ImuTriadErrorModel& model, ImuTriadErrors& drawn, Triad& state);
  Eigen::Vector3d vibration(Triad& state);
  void stepBias(const ImuTriadErrorModel& model, Triad& state);

  ImuErrorModel model_;
  double period_s_;
  double phi_gyro_;
  double phi_accel_;
  double resonator_a1_;
  double resonator_a2_;
  double resonator_unit_rms_;  ///< 1 / rms of the resonator driven by unit white noise
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  ImuDrawnErrors drawn_;
  Triad gyro_;
  Triad accel_;
};

}  // namespace duloc::sim
