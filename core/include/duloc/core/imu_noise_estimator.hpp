// The IMU's measurement noise as the vehicle has it now. A datasheet's white-noise density is
// the sensor on a bench; on a moving vehicle the chassis shakes it (tyres, drive train, pavement),
// and that vibration is far above the filter's model of w and a (random walks). Told the bench
// figure, the IMU measurement (eqs. (8)-(12)) trusts every shake as motion and pulls the biases
// and the pose with it. This estimator measures the noise per axis from the readings themselves:
// the variance of each reading about its recent mean (a first-order high-pass, so the vehicle's
// own slow motion stays out and anything above about a hertz counts), averaged over a few seconds;
// the std used is that, never below the datasheet's.
#pragma once

#include <Eigen/Core>

#include "duloc/common/time.hpp"
#include "duloc/core/imu_measurement.hpp"

namespace duloc::core {

struct ImuNoiseEstimatorParams {
  bool enabled = true;  ///< false: the datasheet figures alone
  /// [s] time constant of the running mean: the high-pass corner is ~0.8 Hz, so everything the
  /// IMU shows faster than the LiDAR's 10 Hz updates can correct counts as noise.
  double mean_time_s = 0.2;
  double variance_time_s = 2.0;  ///< [s] time constant of the variance average
  double max_gap_s = 0.1;        ///< [s] a longer gap between readings restarts the estimate
};

/// Throws std::invalid_argument naming the first bad field.
void validate(const ImuNoiseEstimatorParams& params);

class ImuNoiseEstimator {
 public:
  /// `floor`: the datasheet's std of one reading per axis (density x sqrt(rate)).
  ImuNoiseEstimator(const ImuNoiseEstimatorParams& params, const ImuSigma& floor);

  /// One reading; returns the std to use for it (at least the floor).
  const ImuSigma& update(StampNs stamp, const Eigen::Vector3d& w_m, const Eigen::Vector3d& a_m);
  const ImuSigma& sigma() const { return sigma_; }

 private:
  ImuNoiseEstimatorParams params_;
  ImuSigma floor_;
  ImuSigma sigma_;
  Eigen::Matrix<double, 6, 1> mean_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> variance_ = Eigen::Matrix<double, 6, 1>::Zero();
  double weight_ =
      0.0;  ///< [s] of readings in the variance average (it is trusted after variance_time_s)
  StampNs last_stamp_ = 0;
  bool started_ = false;
};

}  // namespace duloc::core
