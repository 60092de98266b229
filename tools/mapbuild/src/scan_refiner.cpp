// Point-to-plane Gauss-Newton against voxel planes, with an INS prior.
#include "duloc/mapbuild/scan_refiner.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "duloc/core/so3.hpp"
#include "duloc/mapbuild/param_checks.hpp"

namespace duloc::mapbuild {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

}  // namespace

void RefineParams::validate() const {
  requirePositive(map_voxel_m, "RefineParams", "map_voxel_m");
  requirePositive(max_plane_thickness_m, "RefineParams", "max_plane_thickness_m");
  requirePositive(max_residual_m, "RefineParams", "max_residual_m");
  requirePositive(residual_sigma_m, "RefineParams", "residual_sigma_m");
  requirePositive(huber_m, "RefineParams", "huber_m");
  requirePositive(prior_position_sigma_m, "RefineParams", "prior_position_sigma_m");
  requirePositive(prior_angle_sigma_rad, "RefineParams", "prior_angle_sigma_rad");
  requirePositive(convergence_m, "RefineParams", "convergence_m");
  if (min_points_for_plane < 3)
    throw std::invalid_argument("RefineParams.min_points_for_plane must be >= 3");
  if (point_stride < 1 || max_iterations < 1 || min_correspondences < 6) {
    throw std::invalid_argument(
        "RefineParams: point_stride and max_iterations must be >= 1, min_correspondences >= 6");
  }
}

ScanRefiner::ScanRefiner(const RefineParams& params) : params_(params) { params_.validate(); }

void ScanRefiner::addToMap(const DeskewedSweep& sweep) {
  if (fitted_) throw std::logic_error("ScanRefiner::addToMap after align()");
  const double size = params_.map_voxel_m;
  const auto stride = static_cast<std::size_t>(params_.point_stride);
  for (std::size_t i = 0; i < sweep.size(); i += stride) {
    const core::VoxelKey key = core::voxelKeyOf(sweep.p_map[i], size);
    // Relative to the corner (plane_moments.hpp).
    voxels_[key].moments.add(sweep.p_map[i].cast<double>() -
                             Eigen::Vector3d(key.x, key.y, key.z) * size);
  }
}

void ScanRefiner::fitPlane(const core::VoxelKey& key, Voxel& voxel) const {
  voxel.planar = false;
  if (voxel.moments.count < static_cast<std::uint32_t>(params_.min_points_for_plane)) return;
  const PlaneFit fit = mapbuild::fitPlane(voxel.moments);
  voxel.centroid = Eigen::Vector3d(key.x, key.y, key.z) * params_.map_voxel_m + fit.centroid;
  voxel.normal = fit.normal;
  voxel.planar = fit.thickness() <= params_.max_plane_thickness_m &&
                 fit.eigenvalues(1) > 16.0 * fit.eigenvalues(0);
}

void ScanRefiner::fitPlanes() {
  if (fitted_) return;
  fitted_ = true;
  for (auto& [key, voxel] : voxels_) fitPlane(key, voxel);
}

const ScanRefiner::Voxel* ScanRefiner::planeAt(const Eigen::Vector3d& p_map) const {
  // Rounded to float first, as the map's points were.
  const auto it = voxels_.find(core::voxelKeyOf(p_map.cast<float>(), params_.map_voxel_m));
  if (it == voxels_.end() || !it->second.planar) return nullptr;
  return &it->second;
}

RefineResult ScanRefiner::align(const DeskewedSweep& sweep) {
  fitPlanes();
  RefineResult result;
  if (sweep.size() == 0) return result;
  // Rotate about the sweep's sensor position, not the map origin a kilometre away, so that
  // rotation and translation stay decoupled and the prior means what it says.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& o : sweep.origin_map) centre += o.cast<double>();
  centre /= static_cast<double>(sweep.size());
  std::vector<Eigen::Vector3d> q;
  const auto stride = static_cast<std::size_t>(params_.point_stride);
  for (std::size_t i = 0; i < sweep.size(); i += stride)
    q.push_back(sweep.p_map[i].cast<double>() - centre);

  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Vector6d prior_information;
  prior_information << Eigen::Vector3d::Constant(
      1.0 / (params_.prior_position_sigma_m * params_.prior_position_sigma_m)),
      Eigen::Vector3d::Constant(1.0 /
                                (params_.prior_angle_sigma_rad * params_.prior_angle_sigma_rad));
  const double measurement_information =
      1.0 / (params_.residual_sigma_m * params_.residual_sigma_m);
  bool matched = !voxels_.empty();
  for (int iteration = 0; matched && iteration < params_.max_iterations; ++iteration) {
    Matrix6d H = prior_information.asDiagonal();
    // Prior on the correction itself: residual [t; log R], linearised for small corrections.
    const Eigen::AngleAxisd angle_axis(R);
    Vector6d state;
    state << t, angle_axis.angle() * angle_axis.axis();
    Vector6d g = prior_information.cwiseProduct(state);
    std::size_t correspondences = 0;
    for (const Eigen::Vector3d& qi : q) {
      const Eigen::Vector3d p = R * qi + t;
      const Voxel* plane = planeAt(p + centre);
      if (plane == nullptr) continue;
      const double r = plane->normal.dot(p + centre - plane->centroid);
      if (std::abs(r) > params_.max_residual_m) continue;
      Vector6d J;
      J << plane->normal,
          p.cross(plane->normal);  // d r / d (dt, dtheta) for p <- Exp(dtheta) p + dt
      const double w = (std::abs(r) <= params_.huber_m ? 1.0 : params_.huber_m / std::abs(r)) *
                       measurement_information;
      H += w * J * J.transpose();
      g += w * J * r;
      ++correspondences;
    }
    result.correspondences = correspondences;
    result.iterations = iteration + 1;
    if (correspondences < static_cast<std::size_t>(params_.min_correspondences)) {
      matched = false;
      break;
    }
    const Vector6d delta = -H.ldlt().solve(g);
    const Eigen::Matrix3d dR = core::expSO3(delta.tail<3>());
    R = dR * R;
    t = dR * t + delta.head<3>();
    if (delta.head<3>().norm() + 10.0 * delta.tail<3>().norm() < params_.convergence_m) break;
  }
  if (matched) {
    result.T_correction.linear() = R;
    result.T_correction.translation() = t + centre - R * centre;
  } else {
    result.T_correction = Eigen::Isometry3d::Identity();
  }
  return result;
}

}  // namespace duloc::mapbuild
