// Voxel planes from the corrected samples, then per-point Jacobians with each voxel's plane
// parameters eliminated.
#include "duloc/mapbuild/plane_adjustment.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "duloc/core/voxel_key.hpp"
#include "duloc/mapbuild/param_checks.hpp"
#include "duloc/mapbuild/plane_moments.hpp"

namespace duloc::mapbuild {
namespace {

/// One voxel: its points' moments (pass 1), then its plane and the blocks of the elimination (pass
/// 2).
struct Voxel {
  PlaneMoments moments;  ///< relative to the voxel's low corner
  std::uint32_t first_sweep = 0;
  bool many_sweeps = false;
  bool planar = false;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< relative to the samples' origin [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();  ///< in the plane
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitY();
  // With a = (1, (p - c).e1, (p - c).e2), a residual's derivative by the plane's offset and tilts:
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();  ///< sum w a a^T
  Eigen::MatrixXd B;                            ///< sum w a J^T, 3 x (6 heads)
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  ///< sum w a r
};

using VoxelMap = std::unordered_map<core::VoxelKey, Voxel, core::VoxelKeyHash>;

class SamplePositions {
 public:
  explicit SamplePositions(const std::vector<MountCorrection>& corrections) {
    for (const MountCorrection& c : corrections) {
      R_.push_back(c.rotation());
      t_.push_back(c.translation_m);
    }
  }
  /// p_map (relative to the samples' origin) of a sample of head h.
  Eigen::Vector3d at(std::size_t h, const HeadSample& s) const {
    const Eigen::Vector3d p_nominal = R_[h] * s.p_head.cast<double>() + t_[h];
    return s.q_map_nominal.cast<double>() * p_nominal + s.t_map_nominal.cast<double>();
  }
  const Eigen::Matrix3d& R(std::size_t h) const { return R_[h]; }

 private:
  std::vector<Eigen::Matrix3d> R_;
  std::vector<Eigen::Vector3d> t_;
};

void fillVoxels(const CalibrationSamples& samples, const SamplePositions& positions, double voxel_m,
                SweepRange left_out, VoxelMap& voxels) {
  for (std::size_t h = 0; h < samples.headCount(); ++h) {
    for (const HeadSample& s : samples.head(h)) {
      if (left_out.contains(s.sweep)) continue;
      const Eigen::Vector3d p = positions.at(h, s);
      const core::VoxelKey key = core::voxelKeyOf(p.cast<float>(), voxel_m);
      Voxel& voxel = voxels[key];
      if (voxel.moments.count == 0) voxel.first_sweep = s.sweep;
      voxel.many_sweeps = voxel.many_sweeps || s.sweep != voxel.first_sweep;
      voxel.moments.add(p - Eigen::Vector3d(key.x, key.y, key.z) * voxel_m);
    }
  }
}

/// Fits each voxel's plane; returns how many are usable.
std::size_t fitPlanes(const PlaneAdjustmentParams& params, std::size_t dofs, VoxelMap& voxels) {
  std::size_t planes = 0;
  for (auto& [key, voxel] : voxels) {
    if (!voxel.many_sweeps ||
        voxel.moments.count < static_cast<std::uint32_t>(params.min_points_per_plane))
      continue;
    const PlaneFit fit = fitPlane(voxel.moments);
    if (fit.thickness() > params.max_plane_thickness_m ||
        fit.eigenvalues(1) < params.min_planarity * fit.eigenvalues(0)) {
      continue;
    }
    voxel.planar = true;
    voxel.centroid = Eigen::Vector3d(key.x, key.y, key.z) * params.voxel_m + fit.centroid;
    voxel.normal = fit.normal;
    voxel.e1 = fit.normal.unitOrthogonal();
    voxel.e2 = fit.normal.cross(voxel.e1);
    voxel.B = Eigen::MatrixXd::Zero(3, static_cast<Eigen::Index>(dofs));
    ++planes;
  }
  return planes;
}

}  // namespace

void PlaneAdjustmentParams::validate() const {
  requirePositive(voxel_m, "PlaneAdjustmentParams", "voxel_m");
  requirePositive(max_plane_thickness_m, "PlaneAdjustmentParams", "max_plane_thickness_m");
  requirePositive(min_planarity, "PlaneAdjustmentParams", "min_planarity");
  requirePositive(residual_sigma_m, "PlaneAdjustmentParams", "residual_sigma_m");
  requirePositive(cauchy_m, "PlaneAdjustmentParams", "cauchy_m");
  requirePositive(max_residual_m, "PlaneAdjustmentParams", "max_residual_m");
  if (min_points_per_plane < 4)
    throw std::invalid_argument("PlaneAdjustmentParams.min_points_per_plane must be >= 4");
}

NormalEquations linearizePlaneAdjustment(const CalibrationSamples& samples,
                                         const std::vector<MountCorrection>& corrections,
                                         const PlaneAdjustmentParams& params, SweepRange left_out) {
  if (corrections.size() != samples.headCount()) {
    throw std::invalid_argument("linearizePlaneAdjustment: " + std::to_string(corrections.size()) +
                                " corrections for " + std::to_string(samples.headCount()) +
                                " heads");
  }
  const auto dofs = static_cast<Eigen::Index>(6 * samples.headCount());
  const SamplePositions positions(corrections);
  VoxelMap voxels;
  fillVoxels(samples, positions, params.voxel_m, left_out, voxels);
  NormalEquations out;
  out.H = Eigen::MatrixXd::Zero(dofs, dofs);
  out.g = Eigen::VectorXd::Zero(dofs);
  out.planes = fitPlanes(params, static_cast<std::size_t>(dofs), voxels);
  const double information = 1.0 / (params.residual_sigma_m * params.residual_sigma_m);
  const double c2 = params.cauchy_m * params.cauchy_m;
  double weighted_sq = 0.0;
  double weights = 0.0;
  for (std::size_t h = 0; h < samples.headCount(); ++h) {
    const Eigen::Index at = static_cast<Eigen::Index>(6 * h);
    for (const HeadSample& s : samples.head(h)) {
      if (left_out.contains(s.sweep)) continue;
      const Eigen::Vector3d p = positions.at(h, s);
      const auto it = voxels.find(core::voxelKeyOf(p.cast<float>(), params.voxel_m));
      if (it == voxels.end() || !it->second.planar) continue;
      Voxel& voxel = it->second;
      const Eigen::Vector3d d = p - voxel.centroid;
      const double r = voxel.normal.dot(d);
      if (std::abs(r) > params.max_residual_m) continue;
      const double w_robust = 1.0 / (1.0 + r * r / c2);  // Cauchy IRLS weight
      const double w = w_robust * information;
      const Eigen::Vector3d normal_nominal =
          s.q_map_nominal.cast<double>().conjugate() * voxel.normal;
      const RowVector6d J = mountJacobian(normal_nominal, s.p_head.cast<double>(), positions.R(h));
      const Eigen::Vector3d a(1.0, d.dot(voxel.e1), d.dot(voxel.e2));
      out.H.block<6, 6>(at, at) += w * J.transpose() * J;
      out.g.segment<6>(at) += w * r * J.transpose();
      voxel.A += w * a * a.transpose();
      voxel.B.block<3, 6>(0, at) += w * a * J;
      voxel.b += w * r * a;
      out.cost += 0.5 * c2 * std::log1p(r * r / c2) * information;
      weighted_sq += w_robust * r * r;
      weights += w_robust;
      ++out.points;
    }
  }
  // Schur complement of each plane's (offset, tilt, tilt). A pseudo-inverse: a voxel whose
  // points lie on a line has no tilt across it, and B and b have no part there either.
  for (const auto& entry : voxels) {
    const Voxel& voxel = entry.second;
    if (!voxel.planar || voxel.A(0, 0) <= 0.0) continue;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(voxel.A);
    const Eigen::Vector3d lambda = solver.eigenvalues();
    Eigen::Vector3d inverse_lambda = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
      inverse_lambda(i) = lambda(i) > 1e-9 * lambda(2) ? 1.0 / lambda(i) : 0.0;
    const Eigen::Matrix3d A_pinv =
        solver.eigenvectors() * inverse_lambda.asDiagonal() * solver.eigenvectors().transpose();
    const Eigen::MatrixXd A_pinv_B = A_pinv * voxel.B;
    out.H.noalias() -= voxel.B.transpose() * A_pinv_B;
    out.g.noalias() -= A_pinv_B.transpose() * voxel.b;
  }
  out.rms_residual_m = weights > 0.0 ? std::sqrt(weighted_sq / weights) : 0.0;
  return out;
}

}  // namespace duloc::mapbuild
