// Gauss-Newton over the heads' mount corrections with a prior, restricted to the observed
// directions; jackknife sigmas.
#include "duloc/mapbuild/head_calibrator.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "duloc/mapbuild/param_checks.hpp"

namespace duloc::mapbuild {
namespace {

/// The estimated dofs: per head its rotation, and its translation when estimated.
class DofLayout {
 public:
  DofLayout(std::size_t heads, const HeadCalibrationParams& params) {
    for (std::size_t h = 0; h < heads; ++h) {
      for (int i = 0; i < 6; ++i) {
        if (i >= 3 && !params.estimate_translation) continue;
        index_.push_back(static_cast<Eigen::Index>(6 * h + static_cast<std::size_t>(i)));
        sigma_.push_back(i < 3 ? params.prior_rotation_sigma_rad
                               : params.prior_translation_sigma_m);
      }
    }
  }
  Eigen::Index size() const { return static_cast<Eigen::Index>(index_.size()); }
  Eigen::Index full(Eigen::Index i) const { return index_[static_cast<std::size_t>(i)]; }
  Eigen::VectorXd sigmas() const {
    return Eigen::Map<const Eigen::VectorXd>(sigma_.data(), size());
  }

  Eigen::VectorXd select(const Eigen::VectorXd& v) const {
    Eigen::VectorXd out(size());
    for (Eigen::Index i = 0; i < size(); ++i) out(i) = v(full(i));
    return out;
  }
  Eigen::MatrixXd select(const Eigen::MatrixXd& m) const {
    Eigen::MatrixXd out(size(), size());
    for (Eigen::Index i = 0; i < size(); ++i) {
      for (Eigen::Index j = 0; j < size(); ++j) out(i, j) = m(full(i), full(j));
    }
    return out;
  }
  Eigen::VectorXd state(const std::vector<MountCorrection>& corrections) const {
    Eigen::VectorXd full_state(static_cast<Eigen::Index>(6 * corrections.size()));
    for (std::size_t h = 0; h < corrections.size(); ++h) {
      full_state.segment<3>(static_cast<Eigen::Index>(6 * h)) = corrections[h].rotation_rad;
      full_state.segment<3>(static_cast<Eigen::Index>(6 * h + 3)) = corrections[h].translation_m;
    }
    return select(full_state);
  }
  /// Every correction moved by the estimated dofs' `delta`.
  void apply(const Eigen::VectorXd& delta, std::vector<MountCorrection>& corrections) const {
    Eigen::VectorXd full_delta =
        Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * corrections.size()));
    for (Eigen::Index i = 0; i < size(); ++i) full_delta(full(i)) = delta(i);
    for (std::size_t h = 0; h < corrections.size(); ++h) {
      corrections[h] = corrections[h].plus(full_delta.segment<6>(static_cast<Eigen::Index>(6 * h)));
    }
  }

 private:
  std::vector<Eigen::Index> index_;
  std::vector<double> sigma_;
};

/// The largest rotation and translation of a step over the estimated dofs.
void stepSizes(const DofLayout& dofs, const Eigen::VectorXd& delta,
               CalibrationIteration& iteration) {
  for (Eigen::Index i = 0; i < dofs.size(); ++i) {
    double& largest =
        dofs.full(i) % 6 < 3 ? iteration.max_step_rotation_rad : iteration.max_step_translation_m;
    largest = std::max(largest, std::abs(delta(i)));
  }
}

}  // namespace

void HeadCalibrationParams::validate() const {
  planes.validate();
  requirePositive(prior_rotation_sigma_rad, "HeadCalibrationParams", "prior_rotation_sigma_rad");
  requirePositive(prior_translation_sigma_m, "HeadCalibrationParams", "prior_translation_sigma_m");
  requirePositive(min_information_ratio, "HeadCalibrationParams", "min_information_ratio");
  requirePositive(initial_cauchy_m, "HeadCalibrationParams", "initial_cauchy_m");
  requirePositive(converged_rotation_rad, "HeadCalibrationParams", "converged_rotation_rad");
  requirePositive(converged_translation_m, "HeadCalibrationParams", "converged_translation_m");
  if (max_iterations < 1 || jackknife_iterations < 1) {
    throw std::invalid_argument(
        "HeadCalibrationParams.max_iterations and jackknife_iterations must be >= 1");
  }
  if (jackknife_blocks == 1 || jackknife_blocks < 0) {
    throw std::invalid_argument("HeadCalibrationParams.jackknife_blocks must be 0 (off) or >= 2");
  }
}

HeadCalibrator::HeadCalibrator(const HeadCalibrationParams& params) : params_(params) {
  params_.validate();
}

HeadCalibrator::Solution HeadCalibrator::solve(const CalibrationSamples& samples,
                                               std::vector<MountCorrection> start,
                                               SweepRange left_out, int max_iterations) const {
  const DofLayout dofs(samples.headCount(), params_);
  const Eigen::VectorXd D = dofs.sigmas();  // whitening: u = x / sigma_prior
  Solution out;
  out.corrections = std::move(start);
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    PlaneAdjustmentParams planes = params_.planes;
    planes.cauchy_m =
        std::max(planes.cauchy_m, params_.initial_cauchy_m * std::pow(0.5, iteration));
    const NormalEquations ne = linearizePlaneAdjustment(samples, out.corrections, planes, left_out);
    // Prior-whitened Gauss-Newton: cost 0.5 |data|^2 + 0.5 |u|^2, Hessian S + I, gradient D g + u.
    const Eigen::MatrixXd S = D.asDiagonal() * dofs.select(ne.H) * D.asDiagonal();
    const Eigen::VectorXd u = dofs.state(out.corrections).cwiseQuotient(D);
    const Eigen::VectorXd gradient = D.cwiseProduct(dofs.select(ne.g)) + u;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(S);
    const Eigen::VectorXd& lambda = solver.eigenvalues();
    const Eigen::MatrixXd& V = solver.eigenvectors();
    Eigen::VectorXd du = Eigen::VectorXd::Zero(dofs.size());
    Eigen::MatrixXd covariance_u = Eigen::MatrixXd::Zero(dofs.size(), dofs.size());
    std::vector<Eigen::Index> unobserved;
    for (Eigen::Index k = 0; k < dofs.size(); ++k) {
      const Eigen::VectorXd v = V.col(k);
      if (lambda(k) >= params_.min_information_ratio) {
        du -= v * (v.dot(gradient) / (lambda(k) + 1.0));
        covariance_u += v * v.transpose() / (lambda(k) + 1.0);
      } else {  // unobserved: back to the nominal mount, the prior's sigma
        du -= v * v.dot(u);
        covariance_u += v * v.transpose();
        unobserved.push_back(k);
      }
    }
    const Eigen::VectorXd delta = D.cwiseProduct(du);
    dofs.apply(delta, out.corrections);
    CalibrationIteration record;
    record.rms_residual_m = ne.rms_residual_m;
    record.planes = ne.planes;
    record.points = ne.points;
    stepSizes(dofs, delta, record);
    record.corrections = out.corrections;
    out.summary.history.push_back(record);
    out.summary.iterations = iteration + 1;
    out.summary.information_ratios = lambda.cwiseMax(0.0);
    out.summary.unobserved =
        Eigen::MatrixXd(dofs.size(), static_cast<Eigen::Index>(unobserved.size()));
    for (std::size_t j = 0; j < unobserved.size(); ++j)
      out.summary.unobserved.col(static_cast<Eigen::Index>(j)) = V.col(unobserved[j]);
    out.summary.estimated_dofs = static_cast<std::size_t>(dofs.size());
    out.summary.observed_dofs = static_cast<std::size_t>(dofs.size()) - unobserved.size();
    out.covariance = D.asDiagonal() * covariance_u * D.asDiagonal();
    if (record.max_step_rotation_rad < params_.converged_rotation_rad &&
        record.max_step_translation_m < params_.converged_translation_m) {
      out.summary.converged = true;
      break;
    }
  }
  return out;
}

HeadCalibrationResult HeadCalibrator::calibrate(const CalibrationSamples& samples) const {
  const DofLayout dofs(samples.headCount(), params_);
  Solution full =
      solve(samples, std::vector<MountCorrection>(samples.headCount()), {}, params_.max_iterations);
  Eigen::MatrixXd covariance = full.covariance;
  Eigen::MatrixXd jackknife = Eigen::MatrixXd::Zero(dofs.size(), dofs.size());
  const auto blocks = static_cast<std::size_t>(params_.jackknife_blocks);
  if (blocks >= 2 && samples.sweeps() >= blocks) {
    // Delete-one jackknife over contiguous blocks (Efron and Tibshirani, "An Introduction to the
    // Bootstrap", 1993, eq. (11.5)): var = (K - 1) / K sum_k (x_k - mean)^2.
    std::vector<Eigen::VectorXd> estimates;
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(dofs.size());
    for (std::size_t k = 0; k < blocks; ++k) {
      SweepRange left_out;
      left_out.begin = static_cast<std::uint32_t>(k * samples.sweeps() / blocks);
      left_out.end = static_cast<std::uint32_t>((k + 1) * samples.sweeps() / blocks);
      estimates.push_back(dofs.state(
          solve(samples, full.corrections, left_out, params_.jackknife_iterations).corrections));
      mean += estimates.back() / static_cast<double>(blocks);
    }
    for (const Eigen::VectorXd& x : estimates) jackknife += (x - mean) * (x - mean).transpose();
    jackknife *= static_cast<double>(blocks - 1) / static_cast<double>(blocks);
    // Unobserved directions keep the prior's spread (the jackknife holds them at the nominal).
    const Eigen::VectorXd D = dofs.sigmas();
    const Eigen::MatrixXd& U = full.summary.unobserved;
    covariance = jackknife + D.asDiagonal() * U * U.transpose() * D.asDiagonal();
  }
  HeadCalibrationResult result = full.summary;
  for (std::size_t h = 0; h < samples.headCount(); ++h) {
    HeadMountEstimate estimate;
    estimate.correction = full.corrections[h];
    for (Eigen::Index i = 0; i < dofs.size(); ++i) {
      const Eigen::Index f = dofs.full(i);
      if (static_cast<std::size_t>(f / 6) != h) continue;
      const int axis = static_cast<int>(f % 6);
      const double formal = std::sqrt(std::max(0.0, full.covariance(i, i)));
      const double sigma = std::sqrt(std::max(0.0, covariance(i, i)));
      if (axis < 3) {
        estimate.formal_rotation_sigma_rad(axis) = formal;
        estimate.rotation_sigma_rad(axis) = sigma;
      } else {
        estimate.formal_translation_sigma_m(axis - 3) = formal;
        estimate.translation_sigma_m(axis - 3) = sigma;
      }
    }
    result.heads.push_back(estimate);
  }
  return result;
}

}  // namespace duloc::mapbuild
