// One standard deviation of the pose error in the directions the fleet talks about, from the
// filter's error-state covariance (position block in `map`, rotation as its right perturbation).
#pragma once

#include "duloc/core/state.hpp"

namespace duloc::core {

/// [m] sqrt of the largest eigenvalue of the 3x3 position block: the worst direction in 3D.
double positionSigmaM(const ErrorMatrix& P);
/// [m] sqrt of the largest eigenvalue of the 2x2 xy block of the position: the worst horizontal
/// direction.
double horizontalSigmaM(const ErrorMatrix& P);
/// [m] sqrt of the position's P_zz.
double verticalSigmaM(const ErrorMatrix& P);
/// [rad] sqrt of the variance of the rotation error about the IMU's z axis.
double yawSigmaRad(const ErrorMatrix& P);

}  // namespace duloc::core
