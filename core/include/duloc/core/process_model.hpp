// The forward model of paper eq. (3)-(4) in the Point-LIO form (docs/ESTIMATOR.md): w and a are
// the bias-free body angular velocity and specific force, held by random walks, so that the IMU is
// a measurement (eqs. (8)-(12)) and the constant-velocity model (eq. (5)) is the same propagation
// with the acceleration in the map frame held at zero.
#pragma once

#include "duloc/core/state.hpp"

namespace duloc::core {

/// Continuous-time noise densities of the process (eq. (2)).
struct ProcessNoise {
  double angular_velocity_walk = 2.0;  ///< n_w: how fast w may change [rad/s^2/sqrt(Hz)]
  double acceleration_walk = 8.0;      ///< n_a: how fast a may change [m/s^3/sqrt(Hz)]
  double gyro_bias_walk = 2.0e-5;      ///< n_bw [rad/s^2/sqrt(Hz)]
  double accel_bias_walk = 4.0e-4;     ///< n_ba [m/s^3/sqrt(Hz)]
  /// Constant-velocity mode only: the velocity and angular velocity are no longer measured, so
  /// they wander by these densities until a LiDAR update corrects them.
  double cv_velocity_walk = 0.3;          ///< [m/s^2/sqrt(Hz)] (a vehicle's 1 m/s^2 over a sweep)
  double cv_angular_velocity_walk = 0.1;  ///< [rad/s^2/sqrt(Hz)], replaces angular_velocity_walk
};

enum class PropagationMode {
  kImu,              ///< eq. (4): dv/dt = R a + g with a from the state (IMU-driven)
  kConstantVelocity  ///< eq. (5): w and the body-frame velocity held (a constant turn), no IMU
};

/// x <- x boxplus (dt f(x, 0)) and P <- F P F^T + Q(dt) (eq. (3)).
void propagate(State& x, ErrorMatrix& P, double dt, PropagationMode mode,
               const ProcessNoise& noise);

/// The state after dt without touching a covariance (deskewing, pose output between updates).
State predictState(const State& x, double dt, PropagationMode mode);

/// F = d(x_{i+1} boxminus xhat_{i+1}) / d(x_i boxminus xhat_i) at x, for tests and propagate().
ErrorMatrix processJacobian(const State& x, double dt, PropagationMode mode);

}  // namespace duloc::core
