// IMU stream synthesis: ideal reading, bias and white noise, clipping, then the driver faults.
#include "duloc/sim/motion/imu_simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "duloc/sim/motion/imu_model.hpp"

namespace duloc::sim {
namespace {

void requireNonNegative(double value, const char* field) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(fmt::format("{} must be >= 0 and finite, got {}", field, value));
  }
}

void validateNoise(const ImuNoise& noise) {
  if (!(noise.rate_hz > 0.0)) {
    throw std::invalid_argument(fmt::format("ImuNoise.rate_hz must be > 0, got {}", noise.rate_hz));
  }
  requireNonNegative(noise.gyro_noise_density, "ImuNoise.gyro_noise_density");
  requireNonNegative(noise.accel_noise_density, "ImuNoise.accel_noise_density");
  requireNonNegative(noise.gyro_bias_random_walk, "ImuNoise.gyro_bias_random_walk");
  requireNonNegative(noise.accel_bias_random_walk, "ImuNoise.accel_bias_random_walk");
  requireNonNegative(noise.gyro_initial_bias_sigma, "ImuNoise.gyro_initial_bias_sigma");
  requireNonNegative(noise.accel_initial_bias_sigma, "ImuNoise.accel_initial_bias_sigma");
  if (!(noise.gyro_range > 0.0) || !(noise.accel_range > 0.0)) {
    throw std::invalid_argument(
        fmt::format("ImuNoise.gyro_range and accel_range must be > 0, got {}, {}", noise.gyro_range,
                    noise.accel_range));
  }
}

void validateFaults(const ImuFaults& faults) {
  requireNonNegative(faults.stamp_jitter_sigma_s, "ImuFaults.stamp_jitter_sigma_s");
  if (faults.stamp_resolution_ns < 1) {
    throw std::invalid_argument(fmt::format("ImuFaults.stamp_resolution_ns must be >= 1, got {}",
                                            faults.stamp_resolution_ns));
  }
  for (std::size_t i = 0; i < faults.dropouts.size(); ++i) {
    if (!(faults.dropouts[i].duration_s >= 0.0) || !std::isfinite(faults.dropouts[i].start_s)) {
      throw std::invalid_argument(
          fmt::format("ImuFaults.dropouts[{}] needs a finite start and duration >= 0", i));
    }
  }
}

// Clips each axis to +-range; true if any axis was clipped.
bool clip(Eigen::Vector3d& v, double range) {
  const Eigen::Vector3d clipped = v.cwiseMax(-range).cwiseMin(range);
  const bool changed = clipped != v;
  v = clipped;
  return changed;
}

}  // namespace

ImuSimulator::ImuSimulator(const VehicleTrajectory& trajectory, const VehicleRig& rig,
                           const ImuSimulatorParams& params, std::uint64_t seed, StampNs t0_ns)
    : trajectory_(&trajectory),
      T_lidar_imu_(rig.T_lidar_imu),
      noise_(rig.imu),
      params_(params),
      t0_ns_(t0_ns),
      period_s_(1.0 / rig.imu.rate_hz),
      noise_rng_(seed ^ 0x1a0157eULL),
      bias_rng_(seed ^ 0xb1a5ULL),
      stamp_rng_(seed ^ 0x57a3bULL) {
  validateNoise(noise_);
  validateFaults(params_.faults);
  if (params_.errors) {
    errors_ = std::make_unique<ImuErrorProcess>(*params_.errors, noise_.rate_hz, seed ^ 0xe7707ULL);
    return;
  }
  gyro_bias_ = gaussian3(bias_rng_, noise_.gyro_initial_bias_sigma);
  accel_bias_ = gaussian3(bias_rng_, noise_.accel_initial_bias_sigma);
}

Eigen::Vector3d ImuSimulator::gaussian3(std::mt19937_64& rng, double sigma) {
  const double x = normal_(rng);
  const double y = normal_(rng);
  const double z = normal_(rng);
  return sigma * Eigen::Vector3d(x, y, z);
}

bool ImuSimulator::droppedOut(double t) const {
  return std::any_of(
      params_.faults.dropouts.begin(), params_.faults.dropouts.end(),
      [t](const ImuDropout& d) { return t >= d.start_s && t < d.start_s + d.duration_s; });
}

StampNs ImuSimulator::stampOf(double t) {
  const double jitter = params_.faults.stamp_jitter_sigma_s * normal_(stamp_rng_);
  const StampNs raw = t0_ns_ + fromSeconds(t + jitter);
  const std::int64_t q = params_.faults.stamp_resolution_ns;
  if (q == 1) return raw;
  return static_cast<StampNs>(std::llround(static_cast<double>(raw) / static_cast<double>(q))) * q;
}

ImuSample ImuSimulator::reading(double t) {
  const double sqrt_dt = std::sqrt(period_s_);
  const BodyState body = trajectory_->at(std::min(t, trajectory_->duration()));
  ImuSample sample = idealImu(body, T_lidar_imu_, params_.gravity_map);
  if (errors_) {
    errors_->apply(sample.angular_velocity, sample.linear_acceleration, body.v_map.norm());
    sample.angular_velocity += gaussian3(noise_rng_, noise_.gyro_noise_density / sqrt_dt);
    sample.linear_acceleration += gaussian3(noise_rng_, noise_.accel_noise_density / sqrt_dt);
    return sample;
  }
  sample.angular_velocity +=
      gyro_bias_ + gaussian3(noise_rng_, noise_.gyro_noise_density / sqrt_dt);
  sample.linear_acceleration +=
      accel_bias_ + gaussian3(noise_rng_, noise_.accel_noise_density / sqrt_dt);
  gyro_bias_ += gaussian3(bias_rng_, noise_.gyro_bias_random_walk * sqrt_dt);
  accel_bias_ += gaussian3(bias_rng_, noise_.accel_bias_random_walk * sqrt_dt);
  return sample;
}

std::vector<ImuSample> ImuSimulator::generateUntil(double t_end_s) {
  std::vector<ImuSample> out;
  for (;; ++next_index_) {
    const double t = static_cast<double>(next_index_) / noise_.rate_hz;
    if (t >= t_end_s || t > trajectory_->duration() + 1e-9) break;
    ImuSample sample = reading(t);
    const bool clipped_gyro = clip(sample.angular_velocity, noise_.gyro_range);
    const bool clipped_accel = clip(sample.linear_acceleration, noise_.accel_range);
    if (clipped_gyro || clipped_accel) ++saturated_;
    sample.stamp = stampOf(t);
    if (!droppedOut(t)) out.push_back(sample);
  }
  return out;
}

std::vector<ImuSample> ImuSimulator::generateAll() {
  return generateUntil(trajectory_->duration() + period_s_);
}

}  // namespace duloc::sim
