// Online per-head mount calibration against the prior map (see head_calibrator.hpp).
#include "duloc/core/head_calibrator.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>

#include "duloc/core/point_to_plane.hpp"
#include "duloc/core/so3.hpp"

namespace duloc::core {

void validate(const HeadCalibrationParams& params) {
  const auto require = [](bool ok, const char* name, const char* rule) {
    if (!ok)
      throw std::invalid_argument(std::string("HeadCalibrationParams.") + name + " must be " +
                                  rule);
  };
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  require(params.period_sweeps >= 1, "period_sweeps", ">= 1");
  require(params.forgetting > 0.0 && params.forgetting <= 1.0, "forgetting", "in (0, 1]");
  require(positive(params.prior_rotation), "prior_rotation", "finite and > 0 [rad]");
  require(positive(params.prior_translation), "prior_translation", "finite and > 0 [m]");
  require(positive(params.gate), "gate", "finite and > 0 [m]");
  require(params.min_points >= 6, "min_points", ">= 6");
  require(positive(params.max_rotation), "max_rotation", "finite and > 0 [rad]");
  require(positive(params.max_translation), "max_translation", "finite and > 0 [m]");
}

HeadCalibrator::HeadCalibrator(const HeadCalibrationParams& params, std::vector<HeadMount> heads)
    : params_(params),
      heads_(std::move(heads)),
      estimates_(heads_.size()),
      information_(heads_.size(), Matrix6::Zero()),
      gradient_(heads_.size(), Vector6::Zero()),
      base_corrections_(heads_.size(), Eigen::Isometry3d::Identity()) {
  validate(params_);
  for (std::size_t h = 0; h < heads_.size(); ++h) {
    estimates_[h].sigma << Eigen::Vector3d::Constant(params_.prior_rotation),
        Eigen::Vector3d::Constant(params_.prior_translation);
  }
}

int HeadCalibrator::headOf(std::uint16_t ring) const {
  for (std::size_t h = 0; h < heads_.size(); ++h) {
    if (ring >= heads_[h].first_ring && ring < heads_[h].first_ring + heads_[h].rings)
      return static_cast<int>(h);
  }
  return -1;
}

Eigen::Isometry3d HeadCalibrator::baseCorrection(int head) const {
  const HeadCorrection& c = estimates_[static_cast<std::size_t>(head)];
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  delta.linear() = expSO3(c.rotation);
  delta.translation() = c.translation;
  const Eigen::Isometry3d& T_base_head = heads_[static_cast<std::size_t>(head)].T_base_head;
  return T_base_head * delta * T_base_head.inverse();
}

void HeadCalibrator::correct(std::vector<TimedPoint>& points) const {
  if (!active()) return;
  for (TimedPoint& point : points) {
    const int head = headOf(point.ring);
    if (head >= 0)
      point.p_lidar = base_corrections_[static_cast<std::size_t>(head)] * point.p_lidar;
  }
}

Eigen::Matrix<double, 3, 6> HeadCalibrator::pointJacobian(int head,
                                                          const Eigen::Vector3d& p_base) const {
  // p_base = R_bh (Exp(phi) p_head + rho) + t_bh; with v = Exp(phi) p_head (the point in the head
  // frame as corrected), a right perturbation Exp(phi) Exp(dphi) moves it by -R_bh Exp(phi)
  // [p_head]x dphi = -R_bh [v]x Exp(phi) dphi, and rho by R_bh.
  const HeadCorrection& c = estimates_[static_cast<std::size_t>(head)];
  const Eigen::Isometry3d& T_base_head = heads_[static_cast<std::size_t>(head)].T_base_head;
  const Eigen::Matrix3d& R_bh = T_base_head.linear();
  const Eigen::Vector3d v = R_bh.transpose() * (p_base - T_base_head.translation()) - c.translation;
  Eigen::Matrix<double, 3, 6> J;
  J.leftCols<3>() = -R_bh * hat(v) * expSO3(c.rotation);
  J.rightCols<3>() = R_bh;
  return J;
}

void HeadCalibrator::observe(const State& x, const std::vector<TimedPoint>& points,
                             const PriorMap& prior, double point_sigma) {
  if (!active()) return;
  if (++sweeps_ % params_.period_sweeps != 0) return;
  step(x, points, prior, point_sigma);
}

void HeadCalibrator::step(const State& x, const std::vector<TimedPoint>& points,
                          const PriorMap& prior, double point_sigma) {
  std::vector<Matrix6> information(heads_.size(), Matrix6::Zero());
  std::vector<Vector6> gradient(heads_.size(), Vector6::Zero());
  std::vector<int> used(heads_.size(), 0);
  const Eigen::Matrix3d R_map_lidar = x.R_map_imu * x.R_imu_lidar;
  for (const TimedPoint& point : points) {
    const int head = headOf(point.ring);
    if (head < 0) continue;
    const Eigen::Vector3d p_map = pointInMap(x, point.p_lidar);
    const std::optional<PriorMatch> match = prior.findPlane(p_map);
    if (!match) continue;
    const double r = match->plane.normal.dot(p_map - match->plane.point);
    if (std::abs(r) > params_.gate) continue;
    const double thickness = match->thickness;
    const double weight = 1.0 / (point_sigma * point_sigma + thickness * thickness);
    const Eigen::Matrix<double, 1, 6> J =
        match->plane.normal.transpose() * R_map_lidar * pointJacobian(head, point.p_lidar);
    const std::size_t h = static_cast<std::size_t>(head);
    Vector6 delta;
    delta << estimates_[h].rotation, estimates_[h].translation;
    information[h] += weight * J.transpose() * J;
    gradient[h] += weight * J.transpose() * (r - J.dot(delta));
    ++used[h];
  }
  for (std::size_t h = 0; h < heads_.size(); ++h) {
    estimates_[h].points = used[h];
    if (used[h] < params_.min_points) continue;
    information_[h] = params_.forgetting * information_[h] + information[h];
    gradient_[h] = params_.forgetting * gradient_[h] + gradient[h];
    ++estimates_[h].steps;
    solve(h);
  }
}

void HeadCalibrator::solve(std::size_t head) {
  // Minimises sum (r + J (delta - delta_k))^2 / sigma^2 over the remembered steps plus the prior
  // |delta|^2 / prior^2: (A + Lambda_0) delta = -b, b = sum J^T W (r - J delta_k).
  Vector6 prior_information;
  prior_information << Eigen::Vector3d::Constant(1.0 /
                                                 (params_.prior_rotation * params_.prior_rotation)),
      Eigen::Vector3d::Constant(1.0 / (params_.prior_translation * params_.prior_translation));
  Matrix6 A = information_[head];
  A.diagonal() += prior_information;
  // Rotation only: the translations stay at zero, so their columns leave the problem.
  const int n = params_.estimate_translation ? 6 : 3;
  const Eigen::MatrixXd A_used = A.topLeftCorner(n, n);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(A_used);
  Vector6 delta = Vector6::Zero();
  delta.head(n) = -ldlt.solve(gradient_[head].head(n));
  HeadCorrection& c = estimates_[head];
  if (!delta.allFinite() || delta.head<3>().norm() > params_.max_rotation ||
      delta.tail<3>().norm() > params_.max_translation) {
    ++c.rejected;
    return;
  }
  c.rotation = delta.head<3>();
  c.translation = delta.tail<3>();
  c.sigma.setZero();
  c.sigma.head(n) = ldlt.solve(Eigen::MatrixXd::Identity(n, n)).diagonal().cwiseSqrt();
  base_corrections_[head] = baseCorrection(static_cast<int>(head));
}

}  // namespace duloc::core
