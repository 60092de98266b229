// Plane fit by the eigen decomposition of the points' covariance.
#include "duloc/mapbuild/plane_moments.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace duloc::mapbuild {

double PlaneFit::thickness() const { return std::sqrt(std::max(0.0, eigenvalues(0))); }

PlaneFit fitPlane(const PlaneMoments& moments) {
  const double n = static_cast<double>(std::max<std::uint32_t>(moments.count, 1));
  PlaneFit fit;
  fit.centroid = moments.sum / n;
  const Eigen::Matrix3d covariance = moments.outer / n - fit.centroid * fit.centroid.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  // Eigenvalues ascend: the smallest is the variance across the plane.
  fit.eigenvalues = solver.eigenvalues();
  fit.normal = solver.eigenvectors().col(0);
  return fit;
}

}  // namespace duloc::mapbuild
