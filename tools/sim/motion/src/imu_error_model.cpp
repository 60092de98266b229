// ADIS16470-class error figures and the per-sample error process (Eq. I1 in the header).
#include "duloc/sim/motion/imu_error_model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "duloc/common/angles.hpp"
#include "duloc/sim/require_finite.hpp"

namespace duloc::sim {
namespace {

constexpr double kDeg = kRadPerDeg;
constexpr double kG = 9.80665;                    // [m/s^2]
constexpr double kGaussMarkovAllanPeak = 0.6164;  // max over T of ADEV / sigma of a GM process

void validateTriad(const ImuTriadErrorModel& m, const std::string& name) {
  requireNonNegative(m.bias_instability, "ImuErrorModel." + name + ".bias_instability");
  requireNonNegative(m.bias_random_walk, "ImuErrorModel." + name + ".bias_random_walk");
  requireNonNegative(m.turn_on_bias_sigma, "ImuErrorModel." + name + ".turn_on_bias_sigma");
  requireNonNegative(m.scale_sigma, "ImuErrorModel." + name + ".scale_sigma");
  requireNonNegative(m.misalignment_sigma, "ImuErrorModel." + name + ".misalignment_sigma");
  requireNonNegative(m.vibration_rms_per_speed,
                     "ImuErrorModel." + name + ".vibration_rms_per_speed");
  if (!(m.bias_correlation_time_s > 0.0) || !std::isfinite(m.bias_correlation_time_s)) {
    throw std::invalid_argument(
        fmt::format("ImuErrorModel.{}.bias_correlation_time_s must be > 0, got {}", name,
                    m.bias_correlation_time_s));
  }
}

// Stationary variance of y(k) = a1 y(k-1) + a2 y(k-2) + e(k) for unit-variance white e.
double ar2Variance(double a1, double a2) {
  return (1.0 - a2) / ((1.0 + a2) * ((1.0 - a2) * (1.0 - a2) - a1 * a1));
}

}  // namespace

void ImuErrorModel::validate(double rate_hz) const {
  validateTriad(gyro, "gyro");
  validateTriad(accel, "accel");
  if (!(vibration_centre_hz > 0.0) || !(vibration_centre_hz < 0.5 * rate_hz) ||
      !(vibration_bandwidth_hz > 0.0)) {
    throw std::invalid_argument(
        fmt::format("ImuErrorModel: the vibration band (centre {} Hz, width {} Hz) must lie in (0, "
                    "{} Hz), the IMU's Nyquist band",
                    vibration_centre_hz, vibration_bandwidth_hz, 0.5 * rate_hz));
  }
}

ImuErrorModel adis16470ErrorModel() {
  ImuErrorModel m;
  // Datasheet (ADIS16470 Rev. C, features and Table 1): in-run bias stability 8 deg/h, 13 ug.
  m.gyro.bias_instability = 8.0 / 3600.0 * kDeg;
  m.accel.bias_instability = 13e-6 * kG;
  // Rate random walk: reaches half the bias stability in the Allan deviation at 1 h (T / 3 = 1200
  // s).
  m.gyro.bias_random_walk = 0.5 * m.gyro.bias_instability / std::sqrt(1200.0);
  m.accel.bias_random_walk = 0.5 * m.accel.bias_instability / std::sqrt(1200.0);
  // Assumed residuals of the factory calibration (REALISM.md): turn-on bias, scale, misalignment.
  m.gyro.turn_on_bias_sigma = 0.05 * kDeg;
  m.accel.turn_on_bias_sigma = 2e-3 * kG;
  m.gyro.scale_sigma = m.accel.scale_sigma = 1e-3;
  m.gyro.misalignment_sigma = m.accel.misalignment_sigma = 0.05 * kDeg;
  // Drive vibration of a rigidly mounted IMU on a heavy IGV on concrete (REALISM.md): at 6 m/s
  // 0.24 m/s^2 and 0.18 deg/s rms in a 10-30 Hz band.
  m.gyro.vibration_rms_per_speed = 0.03 * kDeg;
  m.accel.vibration_rms_per_speed = 0.04;
  return m;
}

ImuNoise adis16470Datasheet(double rate_hz) {
  const ImuErrorModel m = adis16470ErrorModel();
  ImuNoise n;
  n.gyro_noise_density = 0.008 * kDeg;   // rate noise density 0.008 deg/s/sqrt(Hz)
  n.accel_noise_density = 0.037 / 60.0;  // velocity random walk 0.037 m/s/sqrt(h)
  // A user's bias random walk: the in-run stability reached within ~100 s.
  n.gyro_bias_random_walk = m.gyro.bias_instability / std::sqrt(100.0);
  n.accel_bias_random_walk = m.accel.bias_instability / std::sqrt(100.0);
  n.gyro_initial_bias_sigma = m.gyro.turn_on_bias_sigma;
  n.accel_initial_bias_sigma = m.accel.turn_on_bias_sigma;
  n.gyro_range = 2000.0 * kDeg;  // +-2000 deg/s
  n.accel_range = 40.0 * kG;     // +-40 g
  n.rate_hz = rate_hz;
  return n;
}

ImuErrorProcess::ImuErrorProcess(const ImuErrorModel& model, double rate_hz, std::uint64_t seed)
    : model_(model), period_s_(1.0 / rate_hz), rng_(seed ^ 0xad1516470ULL) {
  if (!(rate_hz > 0.0))
    throw std::invalid_argument(
        fmt::format("ImuErrorProcess: rate_hz must be > 0, got {}", rate_hz));
  model_.validate(rate_hz);
  phi_gyro_ = std::exp(-period_s_ / model_.gyro.bias_correlation_time_s);
  phi_accel_ = std::exp(-period_s_ / model_.accel.bias_correlation_time_s);
  const double r = std::exp(-M_PI * model_.vibration_bandwidth_hz * period_s_);
  resonator_a1_ = 2.0 * r * std::cos(2.0 * M_PI * model_.vibration_centre_hz * period_s_);
  resonator_a2_ = -r * r;
  resonator_unit_rms_ = 1.0 / std::sqrt(ar2Variance(resonator_a1_, resonator_a2_));
  initTriad(model_.gyro, drawn_.gyro, gyro_);
  initTriad(model_.accel, drawn_.accel, accel_);
}

Eigen::Vector3d ImuErrorProcess::gaussian3(double sigma) {
  const double x = normal_(rng_);
  const double y = normal_(rng_);
  const double z = normal_(rng_);
  return sigma * Eigen::Vector3d(x, y, z);
}

void ImuErrorProcess::initTriad(const ImuTriadErrorModel& model, ImuTriadErrors& drawn,
                                Triad& state) {
  const Eigen::Vector3d scale = gaussian3(model.scale_sigma);
  drawn.scale_misalignment = Eigen::Matrix3d::Identity();
  drawn.scale_misalignment.diagonal() += scale;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (r != c) drawn.scale_misalignment(r, c) = model.misalignment_sigma * normal_(rng_);
    }
  }
  drawn.turn_on_bias = gaussian3(model.turn_on_bias_sigma);
  state.gauss_markov =
      gaussian3(model.bias_instability / kGaussMarkovAllanPeak);  // stationary start
  // Start the resonators in their stationary state: run them for 20 band time constants.
  const int warm_up =
      static_cast<int>(std::ceil(20.0 / (M_PI * model_.vibration_bandwidth_hz * period_s_)));
  for (int k = 0; k < warm_up; ++k) vibration(state);
}

Eigen::Vector3d ImuErrorProcess::vibration(Triad& state) {
  Eigen::Vector3d out;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector2d& y = state.resonator[static_cast<std::size_t>(axis)];
    const double next = resonator_a1_ * y(0) + resonator_a2_ * y(1) + normal_(rng_);
    y = Eigen::Vector2d(next, y(0));
    out(axis) = next * resonator_unit_rms_;
  }
  return out;
}

void ImuErrorProcess::stepBias(const ImuTriadErrorModel& model, Triad& state) {
  const double phi = &model == &model_.gyro ? phi_gyro_ : phi_accel_;
  const double sigma_gm = model.bias_instability / kGaussMarkovAllanPeak;
  state.gauss_markov = phi * state.gauss_markov + gaussian3(sigma_gm * std::sqrt(1.0 - phi * phi));
  state.random_walk += gaussian3(model.bias_random_walk * std::sqrt(period_s_));
}

Eigen::Vector3d ImuErrorProcess::gyroBias() const {
  return drawn_.gyro.turn_on_bias + gyro_.gauss_markov + gyro_.random_walk;
}

Eigen::Vector3d ImuErrorProcess::accelBias() const {
  return drawn_.accel.turn_on_bias + accel_.gauss_markov + accel_.random_walk;
}

void ImuErrorProcess::apply(Eigen::Vector3d& angular_velocity, Eigen::Vector3d& linear_acceleration,
                            double speed_mps) {
  const Eigen::Vector3d w_vibration =
      model_.gyro.vibration_rms_per_speed * speed_mps * vibration(gyro_);
  const Eigen::Vector3d a_vibration =
      model_.accel.vibration_rms_per_speed * speed_mps * vibration(accel_);
  angular_velocity = drawn_.gyro.scale_misalignment * (angular_velocity + w_vibration) + gyroBias();
  linear_acceleration =
      drawn_.accel.scale_misalignment * (linear_acceleration + a_vibration) + accelBias();
  stepBias(model_.gyro, gyro_);
  stepBias(model_.accel, accel_);
}

}  // namespace duloc::sim
