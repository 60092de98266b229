// Standard deviations of the pose from the covariance (see pose_sigma.hpp).
#include "duloc/core/pose_sigma.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "duloc/core/reported_uncertainty.hpp"

namespace duloc::core {
namespace {

constexpr int kP = ErrorIndex::kPosition;
constexpr int kR = ErrorIndex::kRotation;

/// sqrt of a variance that rounding may have left slightly negative.
double sigmaOf(double variance) { return std::sqrt(std::max(0.0, variance)); }

}  // namespace

double positionSigmaM(const ErrorMatrix& P) {
  return positionSigmaM(Eigen::Matrix3d(P.block<3, 3>(kP, kP)));
}

double horizontalSigmaM(const ErrorMatrix& P) {
  return horizontalSigmaM(Eigen::Matrix3d(P.block<3, 3>(kP, kP)));
}

double verticalSigmaM(const ErrorMatrix& P) { return sigmaOf(P(kP + 2, kP + 2)); }

double yawSigmaRad(const ErrorMatrix& P) { return sigmaOf(P(kR + 2, kR + 2)); }

}  // namespace duloc::core
