// Second-order Gauss-Markov pose error on a trajectory (the ideal survey INS).
#include "duloc/sim/motion/ins_noise.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

namespace duloc::sim {
namespace {

void requireNonNegative(double value, const char* field) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string("InsNoiseParams.") + field +
                                " must be finite and >= 0, got " + std::to_string(value));
  }
}

}  // namespace

/// Six axes (dx dy dz, dtheta x y z), each white noise filtered twice by exp(-dt / tau).
class IdealIns::Process {
 public:
  Process(const std::array<double, 6>& sigma, double tau_s, std::uint64_t seed)
      : sigma_(sigma), tau_s_(tau_s), random_(seed) {
    // Two cascaded first-order stages with equal time constants halve the variance of the
    // first stage, so the first stage runs at sqrt(2) sigma; start both in steady state.
    for (std::size_t i = 0; i < 6; ++i) {
      first_[i] = std::sqrt(2.0) * sigma_[i] * normal_(random_);
      second_[i] = sigma_[i] * normal_(random_);
    }
  }

  void advance(double dt_s) {
    const double a = std::exp(-dt_s / tau_s_);
    const double b = std::sqrt(1.0 - a * a);
    for (std::size_t i = 0; i < 6; ++i) {
      first_[i] = a * first_[i] + b * std::sqrt(2.0) * sigma_[i] * normal_(random_);
      second_[i] = a * second_[i] + (1.0 - a) * first_[i];
    }
  }

  Eigen::Vector3d position() const { return {second_[0], second_[1], second_[2]}; }
  Eigen::Vector3d angle() const { return {second_[3], second_[4], second_[5]}; }

 private:
  std::array<double, 6> sigma_;
  double tau_s_;
  std::mt19937_64 random_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::array<double, 6> first_{};
  std::array<double, 6> second_{};
};

void InsNoiseParams::validate() const {
  requireNonNegative(position_sigma_m, "position_sigma_m");
  requireNonNegative(angle_sigma_rad, "angle_sigma_rad");
  if (!std::isfinite(correlation_time_s) || correlation_time_s <= 0.0) {
    throw std::invalid_argument("InsNoiseParams.correlation_time_s must be > 0, got " +
                                std::to_string(correlation_time_s));
  }
}

IdealIns::IdealIns(const InsNoiseParams& params) : params_(params) {
  params_.validate();
  const double p = params_.position_sigma_m;
  const double r = params_.angle_sigma_rad;
  process_ = std::make_unique<Process>(std::array<double, 6>{p, p, p, r, r, r},
                                       params_.correlation_time_s, params_.seed);
}

IdealIns::~IdealIns() = default;

StampedPose IdealIns::measure(const StampedPose& T_map_imu_true, double /*structure_distance_m*/) {
  if (params_.position_sigma_m == 0.0 && params_.angle_sigma_rad == 0.0) return T_map_imu_true;
  process_->advance(started_ ? toSeconds(T_map_imu_true.stamp - previous_) : 0.0);
  started_ = true;
  previous_ = T_map_imu_true.stamp;
  StampedPose out = T_map_imu_true;
  out.position += process_->position();
  out.orientation = (attitudeError(process_->angle()) * T_map_imu_true.orientation).normalized();
  return out;
}

std::array<double, 6> IdealIns::reportedSigma() const {
  const double p = params_.position_sigma_m;
  const double r = params_.angle_sigma_rad;
  return {p, p, p, r, r, r};
}

Trajectory addInsNoise(const Trajectory& T_map_imu, const InsNoiseParams& params) {
  IdealIns ins(params);
  std::vector<StampedPose> noisy;
  noisy.reserve(T_map_imu.size());
  for (const StampedPose& pose : T_map_imu.poses()) noisy.push_back(ins.measure(pose));
  return Trajectory(std::move(noisy));
}

}  // namespace duloc::sim
