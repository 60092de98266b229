// PCA plane fit over a handful of neighbours: the normal is the covariance's smallest eigenvector.
#include "duloc/core/local_map_plane.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace duloc::core {

void PlaneFitParams::validate() const {
  if (min_points < 3) throw std::invalid_argument("PlaneFitParams.min_points must be >= 3");
  if (!(max_point_distance > 0.0)) {
    throw std::invalid_argument("PlaneFitParams.max_point_distance must be > 0 [m]");
  }
  if (!(min_spread >= 0.0))
    throw std::invalid_argument("PlaneFitParams.min_spread must be >= 0 [m]");
}

std::optional<PlaneFit> fitPlane(const std::vector<Eigen::Vector3d>& neighbours,
                                 const PlaneFitParams& params) {
  const std::size_t n = neighbours.size();
  if (n < std::max<std::size_t>(params.min_points, 3)) return std::nullopt;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : neighbours) centroid += p;
  centroid /= static_cast<double>(n);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : neighbours) {
    const Eigen::Vector3d d = p - centroid;
    covariance.noalias() += d * d.transpose();
  }
  covariance /= static_cast<double>(n);

  // Closed form for 3x3: a few hundred ns cheaper than the iterative solver, accurate enough here
  // because the matrix is centred and its entries are of the neighbourhood's size.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(covariance);
  if (solver.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector3d eigenvalues = solver.eigenvalues();  // ascending
  if (!(std::sqrt(std::max(eigenvalues(1), 0.0)) >= params.min_spread)) return std::nullopt;

  PlaneFit fit;
  fit.plane.normal = solver.eigenvectors().col(0).normalized();
  fit.plane.point = centroid;
  double sum_sq = 0.0;
  for (const Eigen::Vector3d& p : neighbours) {
    const double d = std::abs(fit.plane.normal.dot(p - centroid));
    if (d > params.max_point_distance) return std::nullopt;
    fit.max_distance = std::max(fit.max_distance, d);
    sum_sq += d * d;
  }
  fit.rms = std::sqrt(sum_sq / static_cast<double>(n));
  return fit;
}

}  // namespace duloc::core
