// Iterated update of the filter with stacked prior-map and local-map planes (paper eqs. (6)-(7)).
#include "duloc/core/iterated_update.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "duloc/core/so3.hpp"

namespace duloc::core {
namespace {

using I = ErrorIndex;
using Block12 = Eigen::Matrix<double, 12, 12>;
using Vector12 = Eigen::Matrix<double, 12, 1>;

/// H^T R^-1 H and H^T R^-1 r over the 12 non-zero columns, with Huber weights (IRLS).
struct Normal {
  Block12 information = Block12::Zero();
  Vector12 gradient = Vector12::Zero();
  UpdateReport report;
};

Normal accumulate(const State& x, const std::vector<PlaneMatch>& matches,
                  const double (&huber_ks)[2]) {
  Normal normal;
  double squared[2] = {0.0, 0.0};
  // sqrt(w) J^T, a batch of matches per column: H^T R^-1 H is then one small matrix product per
  // batch (vectorised) instead of a 12 x 12 outer product per match.
  constexpr int kBatch = 32;
  Eigen::Matrix<double, 12, kBatch> Jt_batch;
  int filled = 0;
  const auto flush = [&normal, &Jt_batch, &filled]() {
    normal.information.noalias() +=
        Jt_batch.leftCols(filled) * Jt_batch.leftCols(filled).transpose();
    filled = 0;
  };
  for (const PlaneMatch& match : matches) {
    const auto source = static_cast<int>(match.source);
    const double residual =
        -pointToPlaneDistance(x, match.p_lidar, match.plane);  // z - h with z = 0
    const double scaled = std::abs(residual) / match.sigma;
    const double huber_k = huber_ks[source];
    const double huber = scaled <= huber_k ? 1.0 : huber_k / scaled;
    const double weight = huber / (match.sigma * match.sigma);
    const PlaneJacobian J = pointToPlaneJacobian(x, match.p_lidar, match.plane);
    Jt_batch.col(filled++) = std::sqrt(weight) * J.transpose();
    if (filled == kBatch) flush();
    normal.gradient.noalias() += weight * residual * J.transpose();
    ++normal.report.matches[source];
    normal.report.inliers[source] += scaled <= huber_k ? 1 : 0;
    squared[source] += residual * residual;
  }
  if (filled > 0) flush();
  for (int s = 0; s < 2; ++s) {
    const int n = normal.report.matches[s];
    normal.report.residual_rms[s] = n > 0 ? std::sqrt(squared[s] / n) : 0.0;
  }
  return normal;
}

/// Scatters the 12-column blocks into the full error state.
void expand(const Normal& normal, ErrorMatrix& information, ErrorVector& gradient) {
  information.setZero();
  gradient.setZero();
  for (int a = 0; a < 4; ++a) {
    gradient.segment<3>(kPlaneJacobianBlocks[a]) = normal.gradient.segment<3>(3 * a);
    for (int b = 0; b < 4; ++b) {
      information.block<3, 3>(kPlaneJacobianBlocks[a], kPlaneJacobianBlocks[b]) =
          normal.information.block<3, 3>(3 * a, 3 * b);
    }
  }
}

/// J^-1 dx_prior, with J^-1 of d(x_k boxplus d boxminus x_prior)/dd: Jr(dtheta) on the rotation
/// blocks, the identity elsewhere.
ErrorVector inverseStepJacobianTimes(const ErrorVector& dx_prior) {
  ErrorVector out = dx_prior;
  for (const int r : {I::kRotation, I::kExtrinsicRotation}) {
    out.segment<3>(r) = rightJacobianSO3(dx_prior.segment<3>(r)) * dx_prior.segment<3>(r);
  }
  return out;
}

/// P_k^-1 = (J^-1 P J^-T)^-1 = J^T P^-1 J from P^-1: J^-1 is the identity but for two 3 x 3
/// blocks, so this costs a few hundred flops where inverting P_k again would cost tens of
/// thousands.
ErrorMatrix stepInformation(const ErrorMatrix& P_prior_inv, const ErrorVector& dx_prior) {
  ErrorMatrix information = P_prior_inv;
  for (const int r : {I::kRotation, I::kExtrinsicRotation}) {
    const Eigen::Matrix3d J_block = rightJacobianSO3(dx_prior.segment<3>(r)).inverse();
    information.middleCols<3>(r) = (information.middleCols<3>(r) * J_block).eval();
    information.middleRows<3>(r) = (J_block.transpose() * information.middleRows<3>(r)).eval();
  }
  return information;
}

void describeDegeneracy(const Normal& normal, UpdateReport& report) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(normal.information.block<3, 3>(3, 3));
  report.min_position_information = solver.eigenvalues()(0);
  report.weakest_direction = solver.eigenvectors().col(0);
}

}  // namespace

UpdateReport iteratedUpdate(State& x, ErrorMatrix& P, const AssociateFunction& associate,
                            const IteratedUpdateParams& params) {
  const State x_prior = x;
  const ErrorMatrix P_prior = P;
  State x_k = x_prior;
  std::vector<PlaneMatch> matches;
  UpdateReport report;
  ErrorMatrix information;
  ErrorVector gradient;
  const ErrorMatrix P_prior_inv = P_prior.ldlt().solve(ErrorMatrix::Identity());
  Eigen::LDLT<ErrorMatrix> A_ldlt;
  for (int k = 0; k < params.max_iterations; ++k) {
    matches.clear();
    associate(x_k, matches);
    if (matches.empty()) break;
    const Normal normal = accumulate(x_k, matches, params.huber_k);
    expand(normal, information, gradient);
    const ErrorVector dx_prior = x_k.boxminus(x_prior);
    const ErrorMatrix P_k_inv = stepInformation(P_prior_inv, dx_prior);
    // step = (H^T R^-1 H + P^-1)^-1 (H^T R^-1 r - P^-1 J^-1 (x_k boxminus x_prior))
    A_ldlt.compute(information + P_k_inv);
    const ErrorVector step = A_ldlt.solve(gradient - P_k_inv * inverseStepJacobianTimes(dx_prior));
    x_k = x_k.boxplus(step);
    report = normal.report;
    report.iterations = k + 1;
    describeDegeneracy(normal, report);
    if (step.segment<3>(I::kRotation).norm() < params.converged_rotation &&
        step.segment<3>(I::kPosition).norm() < params.converged_translation) {
      report.converged = true;
      break;
    }
  }
  if (report.iterations == 0) {
    P = P_prior;
    return report;
  }
  P = A_ldlt.solve(ErrorMatrix::Identity());  // (I - K H) P = A^-1 at the last iterate
  P = 0.5 * (P + P.transpose());
  x = x_k;
  return report;
}

}  // namespace duloc::core
