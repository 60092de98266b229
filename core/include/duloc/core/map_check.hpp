// The prior-map consistency check: an alignment of the last sweep against the prior map ALONE,
// started from the filter's pose, that says how far the map would move the pose if it were the
// only constraint. In dual and map mode it shows whether the local map holds the pose away from
// the prior map; in lio mode, where the filter never sees the prior map after the start, it is
// the independent signal that the odometry drifted from the map.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "duloc/core/prior_map.hpp"
#include "duloc/core/sweep_preprocessing.hpp"

namespace duloc::core {

struct MapCheckParams {
  int max_points = 300;          ///< points of the sweep used (even subsample); ~1 ms per check
  int iterations = 6;            ///< Gauss-Newton steps, each with a new association
  double gate = 1.0;             ///< [m] larger point-to-plane distances are not associated
  double huber = 0.1;            ///< [m] Huber threshold of the residuals
  double inlier_distance = 0.1;  ///< [m] |distance| of an inlier after the alignment
  int min_matches = 30;          ///< fewer associated points: no result (valid = false)
  double damping = 1e-3;         ///< Levenberg damping added to the normal equations' diagonal
  /// [1/m^2] smallest eigenvalue of the translation block of J^T J below which the alignment is
  /// degenerate (an open quay): the result is still given but flagged.
  double min_information = 20.0;
};

/// Throws std::invalid_argument naming the first bad field.
void validate(const MapCheckParams& params);

struct MapCheckResult {
  bool valid = false;           ///< enough matches to say anything
  bool degenerate = false;      ///< the planes leave a direction unconstrained
  int points = 0;               ///< sweep points tried
  int matches = 0;              ///< of those, with a prior-map plane within the gate at the end
  int inliers = 0;              ///< of those, within inlier_distance after the alignment
  double inlier_ratio = 0.0;    ///< inliers / points, 0..1
  double residual_rms_m = 0.0;  ///< [m] over the matches after the alignment
  /// The correction the map would apply: T_map_imu_aligned = correction * T_map_imu (rotation
  /// about the vehicle's position, so `offset_map` is the position change of the vehicle).
  Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();
  Eigen::Vector3d offset_map = Eigen::Vector3d::Zero();  ///< [m] p_aligned - p_estimated
  double offset_m = 0.0;                                 ///< [m] norm of offset_map (3D)
  double yaw_rad = 0.0;                                  ///< [rad] yaw of the correction, -pi..pi
};

/// Aligns `points_lidar` (deskewed to the sweep end, `lidar` frame) taken at T_map_imu with the
/// extrinsic T_imu_lidar against `prior` (point-to-plane Gauss-Newton, 6 DoF).
MapCheckResult checkAgainstPriorMap(const std::vector<TimedPoint>& points_lidar,
                                    const Eigen::Isometry3d& T_map_imu,
                                    const Eigen::Isometry3d& T_imu_lidar, const PriorMap& prior,
                                    const MapCheckParams& params = {});

}  // namespace duloc::core
