// The IMU's in-vehicle measurement noise from its own readings (see imu_noise_estimator.hpp).
#include "duloc/core/imu_noise_estimator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace duloc::core {

void validate(const ImuNoiseEstimatorParams& params) {
  const auto positive = [](double value, const char* name) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("ImuNoiseEstimatorParams.") + name +
                                  " must be finite and > 0 [s]");
    }
  };
  positive(params.mean_time_s, "mean_time_s");
  positive(params.variance_time_s, "variance_time_s");
  positive(params.max_gap_s, "max_gap_s");
}

ImuNoiseEstimator::ImuNoiseEstimator(const ImuNoiseEstimatorParams& params, const ImuSigma& floor)
    : params_(params), floor_(floor), sigma_(floor) {
  validate(params_);
  if (!(floor_.array() > 0.0).all() || !floor_.allFinite()) {
    throw std::invalid_argument(
        "ImuNoiseEstimator: the datasheet std of every axis must be finite and > 0");
  }
}

const ImuSigma& ImuNoiseEstimator::update(StampNs stamp, const Eigen::Vector3d& w_m,
                                          const Eigen::Vector3d& a_m) {
  if (!params_.enabled) return sigma_;
  Eigen::Matrix<double, 6, 1> reading;
  reading << w_m, a_m;
  const double dt = toSeconds(stamp - last_stamp_);
  if (!started_ || !(dt > 0.0) || dt > params_.max_gap_s) {
    // First reading, or after a gap or out of order: the running mean restarts; the variance
    // average keeps what it knew (the vehicle did not change its vibration in a dropout).
    started_ = true;
    last_stamp_ = stamp;
    mean_ = reading;
    return sigma_;
  }
  last_stamp_ = stamp;
  const double alpha_mean = 1.0 - std::exp(-dt / params_.mean_time_s);
  const double alpha_var = 1.0 - std::exp(-dt / params_.variance_time_s);
  const Eigen::Matrix<double, 6, 1> deviation = reading - mean_;
  mean_ += alpha_mean * deviation;
  // The deviation from the mean before this reading: for white noise its variance is the noise's
  // times 1 + alpha_mean / (2 - alpha_mean) (1.03 at 100 Hz and 0.2 s), a small excess kept.
  variance_ = (1.0 - alpha_var) * variance_ + alpha_var * deviation.cwiseAbs2();
  weight_ = (1.0 - alpha_var) * weight_ + alpha_var;  // bias correction of the young average
  sigma_ = (variance_ / weight_).cwiseSqrt().cwiseMax(floor_);
  return sigma_;
}

}  // namespace duloc::core
