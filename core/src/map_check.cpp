// Point-to-plane Gauss-Newton of the sweep against the prior map alone (see map_check.hpp).
#include "duloc/core/map_check.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "duloc/core/so3.hpp"

namespace duloc::core {

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct Normal {
  Matrix6d H = Matrix6d::Zero();
  Vector6d b = Vector6d::Zero();
  int matches = 0;
  int inliers = 0;
  double squared = 0.0;
};

/// Even subsample of at most `max_points` points, in `map` at the estimated pose.
std::vector<Eigen::Vector3d> samplePoints(const std::vector<TimedPoint>& points,
                                          const Eigen::Isometry3d& T_map_lidar, int max_points) {
  const std::size_t n = points.size();
  const std::size_t stride = std::max<std::size_t>(
      1, (n + static_cast<std::size_t>(max_points) - 1) / static_cast<std::size_t>(max_points));
  std::vector<Eigen::Vector3d> sampled;
  sampled.reserve(n / stride + 1);
  for (std::size_t i = 0; i < n; i += stride) sampled.push_back(T_map_lidar * points[i].p_lidar);
  return sampled;
}

/// Residual r = n^T (R (p - c) + c + t - q) and its Jacobian in (dt, dtheta) with the rotation
/// about the vehicle's position c (left perturbation R <- Exp(dtheta) R): dr/dt = n^T,
/// dr/dtheta = (R (p - c) x n)^T.
Normal accumulate(const std::vector<Eigen::Vector3d>& points, const Eigen::Isometry3d& correction,
                  const Eigen::Vector3d& centre, const PriorMap& prior,
                  const MapCheckParams& params) {
  Normal normal;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d moved =
        correction.linear() * (p - centre) + centre + correction.translation();
    const auto match = prior.findPlane(moved);
    if (!match) continue;
    const double r = match->plane.normal.dot(moved - match->plane.point);
    if (std::abs(r) > params.gate) continue;
    Vector6d J;
    J.head<3>() = match->plane.normal;
    J.tail<3>() = (moved - centre - correction.translation()).cross(match->plane.normal);
    const double w = std::abs(r) <= params.huber ? 1.0 : params.huber / std::abs(r);
    normal.H += w * J * J.transpose();
    normal.b -= w * J * r;
    ++normal.matches;
    normal.inliers += std::abs(r) <= params.inlier_distance ? 1 : 0;
    normal.squared += r * r;
  }
  return normal;
}

}  // namespace

void validate(const MapCheckParams& params) {
  auto fail = [](const std::string& field) {
    throw std::invalid_argument("MapCheckParams." + field + " must be positive");
  };
  if (params.max_points <= 0) fail("max_points");
  if (params.iterations <= 0) fail("iterations");
  if (!(params.gate > 0.0)) fail("gate");
  if (!(params.huber > 0.0)) fail("huber");
  if (!(params.inlier_distance > 0.0)) fail("inlier_distance");
  if (params.min_matches <= 0) fail("min_matches");
  if (!(params.damping >= 0.0)) fail("damping");
}

MapCheckResult checkAgainstPriorMap(const std::vector<TimedPoint>& points_lidar,
                                    const Eigen::Isometry3d& T_map_imu,
                                    const Eigen::Isometry3d& T_imu_lidar, const PriorMap& prior,
                                    const MapCheckParams& params) {
  validate(params);
  MapCheckResult result;
  const std::vector<Eigen::Vector3d> points =
      samplePoints(points_lidar, T_map_imu * T_imu_lidar, params.max_points);
  result.points = static_cast<int>(points.size());
  const Eigen::Vector3d centre = T_map_imu.translation();
  Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();
  Normal normal;
  for (int iteration = 0; iteration < params.iterations; ++iteration) {
    normal = accumulate(points, correction, centre, prior, params);
    if (normal.matches < params.min_matches) return result;
    const Matrix6d H = normal.H + params.damping * Matrix6d::Identity();
    const Vector6d step = H.ldlt().solve(normal.b);
    if (!step.allFinite()) return result;
    Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
    delta.linear() = expSO3(step.tail<3>());
    delta.translation() = step.head<3>();
    // Both rotate about the centre: compose as rotations and translations separately.
    correction.linear() = delta.linear() * correction.linear();
    correction.translation() += delta.translation();
    if (step.norm() < 1e-5) break;
  }
  normal = accumulate(points, correction, centre, prior, params);
  if (normal.matches < params.min_matches) return result;
  result.valid = true;
  result.matches = normal.matches;
  result.inliers = normal.inliers;
  result.inlier_ratio = static_cast<double>(normal.inliers) / static_cast<double>(result.points);
  result.residual_rms_m = std::sqrt(normal.squared / normal.matches);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(normal.H.topLeftCorner<3, 3>());
  result.degenerate = eig.eigenvalues()(0) < params.min_information;
  // As a transform of map points: p' = R (p - c) + c + t = R p + (c - R c + t).
  result.correction.linear() = correction.linear();
  result.correction.translation() =
      centre - correction.linear() * centre + correction.translation();
  result.offset_map = correction.translation();
  result.offset_m =
      result.offset_map.norm();  // vertical drift (lio pitch walk) counts as much as horizontal
  const Eigen::Matrix3d& R = correction.linear();
  result.yaw_rad = std::atan2(R(1, 0), R(0, 0));
  return result;
}

}  // namespace duloc::core
