// Second-order Gauss-Markov pose error on a trajectory.
#include "duloc/mapbuild/ins_noise.hpp"

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace duloc::mapbuild {
namespace {

/// Six axes (dx dy dz, dtheta x y z), each white noise filtered twice by exp(-dt / tau).
class GaussMarkov2 {
 public:
  GaussMarkov2(const std::array<double, 6>& sigma, double tau_s, std::uint64_t seed)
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

void requireNonNegative(double value, const char* field) {
  if (!std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument(std::string("InsNoiseParams.") + field + " must be finite and >= 0, got " +
                                std::to_string(value));
  }
}

}  // namespace

void InsNoiseParams::validate() const {
  requireNonNegative(position_sigma_m, "position_sigma_m");
  requireNonNegative(angle_sigma_rad, "angle_sigma_rad");
  if (!std::isfinite(correlation_time_s) || correlation_time_s <= 0.0) {
    throw std::invalid_argument("InsNoiseParams.correlation_time_s must be > 0, got " +
                                std::to_string(correlation_time_s));
  }
}

Trajectory addInsNoise(const Trajectory& T_map_imu, const InsNoiseParams& params) {
  params.validate();
  if (T_map_imu.empty() || (params.position_sigma_m == 0.0 && params.angle_sigma_rad == 0.0)) return T_map_imu;
  const double p = params.position_sigma_m;
  const double r = params.angle_sigma_rad;
  GaussMarkov2 error({p, p, p, r, r, r}, params.correlation_time_s, params.seed);
  std::vector<StampedPose> noisy;
  noisy.reserve(T_map_imu.size());
  StampNs previous = T_map_imu.startStamp();
  for (const StampedPose& pose : T_map_imu.poses()) {
    error.advance(toSeconds(pose.stamp - previous));
    previous = pose.stamp;
    StampedPose out = pose;
    out.position += error.position();
    const Eigen::Vector3d dtheta = error.angle();
    const double angle = dtheta.norm();
    const Eigen::Quaterniond dq =
        angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle)) : Eigen::Quaterniond::Identity();
    out.orientation = (dq * pose.orientation).normalized();
    noisy.push_back(out);
  }
  return Trajectory(std::move(noisy));
}

}  // namespace duloc::mapbuild
