// Standard deviations of the pose from the covariance (see pose_sigma.hpp).
#include "duloc/core/pose_sigma.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace duloc::core {
namespace {

constexpr int kP = ErrorIndex::kPosition;
constexpr int kR = ErrorIndex::kRotation;

/// sqrt of a variance that rounding may have left slightly negative.
double sigmaOf(double variance) { return std::sqrt(std::max(0.0, variance)); }

}  // namespace

double positionSigmaM(const ErrorMatrix& P) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(P.block<3, 3>(kP, kP));
  return sigmaOf(eig.eigenvalues()(2));
}

double horizontalSigmaM(const ErrorMatrix& P) {
  // The larger eigenvalue of [[a, b], [b, c]] in closed form.
  const double a = P(kP, kP);
  const double c = P(kP + 1, kP + 1);
  const double b = 0.5 * (P(kP, kP + 1) + P(kP + 1, kP));
  return sigmaOf(0.5 * (a + c) + std::hypot(0.5 * (a - c), b));
}

double verticalSigmaM(const ErrorMatrix& P) { return sigmaOf(P(kP + 2, kP + 2)); }

double yawSigmaRad(const ErrorMatrix& P) { return sigmaOf(P(kR + 2, kR + 2)); }

}  // namespace duloc::core
