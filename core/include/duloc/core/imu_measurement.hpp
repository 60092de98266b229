// The IMU as a measurement (paper eqs. (8)-(12), as Point-LIO): a reading (w_m, a_m) observes
// w + b_w and a + b_a. Saturated axes are dropped from the update, not clipped into it.
#pragma once

#include <Eigen/Core>
#include <array>

#include "duloc/core/state.hpp"

namespace duloc::core {

struct ImuMeasurementParams {
  double gyro_noise = 0.01;   ///< std of one reading (density * sqrt(rate)) [rad/s]
  double accel_noise = 0.15;  ///< std of one reading [m/s^2]
  double gyro_saturation =
      8.7;  ///< readings at or beyond this magnitude per axis are dropped [rad/s]
  double accel_saturation = 78.0;  ///< [m/s^2]
  double chi2_gate = 1e4;  ///< reject a reading whose normalised innovation exceeds this (glitches)
};

/// eqs. (10)-(11): the 6 residuals z - h(x) = (w_m - w - b_w, a_m - a - b_a).
Eigen::Matrix<double, 6, 1> imuResidual(const State& x, const Eigen::Vector3d& w_m,
                                        const Eigen::Vector3d& a_m);

/// d h / d dx (6 x 29): identity on the w and b_w blocks (first three rows), a and b_a (last
/// three).
Eigen::Matrix<double, 6, ErrorIndex::kDim> imuJacobian();

struct ImuUpdateResult {
  int axes_used = 0;                   ///< 6 unless saturated axes were dropped
  double normalized_innovation = 0.0;  ///< r^T S^-1 r
  bool rejected = false;               ///< gated out
};

/// Per-axis std of one reading: gyro (rad/s) in the head, accelerometer (m/s^2) in the tail.
using ImuSigma = Eigen::Matrix<double, 6, 1>;

/// The params' gyro_noise and accel_noise on their three axes each.
ImuSigma datasheetSigma(const ImuMeasurementParams& params);

/// One EKF update of x and P with the reading (eq. (12)); linear in the error state, so one step is
/// exact. The reading's noise std per axis is `sigma` (see ImuNoiseEstimator).
ImuUpdateResult updateWithImu(State& x, ErrorMatrix& P, const Eigen::Vector3d& w_m,
                              const Eigen::Vector3d& a_m, const ImuMeasurementParams& params,
                              const ImuSigma& sigma);
/// ... with the params' datasheet noise.
ImuUpdateResult updateWithImu(State& x, ErrorMatrix& P, const Eigen::Vector3d& w_m,
                              const Eigen::Vector3d& a_m, const ImuMeasurementParams& params);

}  // namespace duloc::core
