// The LiDAR point-to-plane measurement of paper eq. (6): a deskewed point p_L of the sweep, mapped
// by the state into the map, against a plane (normal u through q) of the prior or the local map.
#pragma once

#include <Eigen/Core>

#include "duloc/core/state.hpp"

namespace duloc::core {

/// A plane of a map: unit normal and a point on it, in `map`.
struct MapPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// p_M = R_map_imu (R_imu_lidar p_L + p_imu_lidar) + p_map_imu.
Eigen::Vector3d pointInMap(const State& x, const Eigen::Vector3d& p_lidar);

/// eq. (6): signed distance h = u^T (p_M - q) [m]. The measurement is h = 0.
double pointToPlaneDistance(const State& x, const Eigen::Vector3d& p_lidar, const MapPlane& plane);

/// The 12 non-zero columns of dh/ddx, in the order (dtheta, dp, dtheta_IL, dp_IL).
using PlaneJacobian = Eigen::Matrix<double, 1, 12>;
PlaneJacobian pointToPlaneJacobian(const State& x, const Eigen::Vector3d& p_lidar,
                                   const MapPlane& plane);

/// The error-state columns of those 12 entries (ErrorIndex offsets of each 3-block).
constexpr int kPlaneJacobianBlocks[4] = {ErrorIndex::kRotation, ErrorIndex::kPosition,
                                         ErrorIndex::kExtrinsicRotation,
                                         ErrorIndex::kExtrinsicTranslation};

}  // namespace duloc::core
