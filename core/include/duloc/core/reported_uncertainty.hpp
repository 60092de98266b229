// The position uncertainty the vehicle reports: the filter's covariance says how well the pose is
// pinned to the map it matched, with every sweep point an independent witness. What it leaves
// out is what no sweep can see: the prior map's own absolute error (its survey reference's), the
// mounts the filter cannot calibrate (the IMU's lever arm, a translation common to the heads), and,
// when the prior map alone would move the pose (the map check), that disagreement. Reported
// without them, a pose 5 cm off claims 3 mm; the fleet and any integrity check need the sum.
#pragma once

#include <Eigen/Core>

#include "duloc/core/map_check.hpp"
#include "duloc/core/state.hpp"

namespace duloc::core {

struct UnmodelledErrorParams {
  /// [m] 1 sigma of the prior map's absolute horizontal error: its survey reference's (an RTK-INS
  /// holds 2-3 cm; duloc-mapbuild's report gives what the survey's INS said of itself).
  double map_horizontal_m = 0.03;
  double map_vertical_m =
      0.06;  ///< [m] ... vertical (an RTK fix is about twice as loose in height)
  /// [m] 1 sigma per axis of the mount offsets no sweep can observe: the IMU's lever arm and a
  /// translation common to the heads (their build tolerance, vehicle.yaml's drawing).
  double mounts_m = 0.02;
  /// Add the map check's offset (the correction the prior map alone would apply) as a variance.
  bool map_check_disagreement = true;
};

/// Throws std::invalid_argument naming the first bad field.
void validate(const UnmodelledErrorParams& params);

/// [m^2] The reported 3x3 position covariance in `map`: the filter's position block, plus the
/// unmodelled errors, plus offset offset^T of a valid map check (`check` may be null).
Eigen::Matrix3d reportedPositionCovariance(const ErrorMatrix& P,
                                           const UnmodelledErrorParams& params,
                                           const MapCheckResult* check);

/// [m] sqrt of the largest eigenvalue of a position covariance: the worst direction in 3D.
double positionSigmaM(const Eigen::Matrix3d& position_covariance);
/// [m] sqrt of the larger eigenvalue of the xy block of a position covariance.
double horizontalSigmaM(const Eigen::Matrix3d& position_covariance);
/// [m] sqrt of its zz entry.
double verticalSigmaM(const Eigen::Matrix3d& position_covariance);

}  // namespace duloc::core
