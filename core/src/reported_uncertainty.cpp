// The reported position uncertainty (see reported_uncertainty.hpp).
#include "duloc/core/reported_uncertainty.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace duloc::core {

void validate(const UnmodelledErrorParams& params) {
  const auto require = [](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(std::string("UnmodelledErrorParams.") + name +
                                  " must be finite and >= 0 [m]");
    }
  };
  require(params.map_horizontal_m, "map_horizontal_m");
  require(params.map_vertical_m, "map_vertical_m");
  require(params.mounts_m, "mounts_m");
}

Eigen::Matrix3d reportedPositionCovariance(const ErrorMatrix& P,
                                           const UnmodelledErrorParams& params,
                                           const MapCheckResult* check) {
  constexpr int kP = ErrorIndex::kPosition;
  Eigen::Matrix3d C = 0.5 * (P.block<3, 3>(kP, kP) + P.block<3, 3>(kP, kP).transpose());
  const double mounts = params.mounts_m * params.mounts_m;
  C.diagonal() += Eigen::Vector3d(params.map_horizontal_m * params.map_horizontal_m + mounts,
                                  params.map_horizontal_m * params.map_horizontal_m + mounts,
                                  params.map_vertical_m * params.map_vertical_m + mounts);
  if (params.map_check_disagreement && check != nullptr && check->valid &&
      check->offset_map.allFinite()) {
    C += check->offset_map * check->offset_map.transpose();
  }
  return C;
}

double positionSigmaM(const Eigen::Matrix3d& C) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
  return std::sqrt(std::max(0.0, eig.eigenvalues()(2)));
}

double horizontalSigmaM(const Eigen::Matrix3d& C) {
  // The larger eigenvalue of [[a, b], [b, c]] in closed form.
  const double a = C(0, 0);
  const double c = C(1, 1);
  const double b = 0.5 * (C(0, 1) + C(1, 0));
  return std::sqrt(std::max(0.0, 0.5 * (a + c) + std::hypot(0.5 * (a - c), b)));
}

double verticalSigmaM(const Eigen::Matrix3d& C) { return std::sqrt(std::max(0.0, C(2, 2))); }

}  // namespace duloc::core
