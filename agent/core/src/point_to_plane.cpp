// Point-to-plane residual and Jacobian (paper eq. (6)), right perturbations as in eq. (3).
#include "duloc/core/point_to_plane.hpp"

#include "duloc/core/so3.hpp"

namespace duloc::core {

Eigen::Vector3d pointInMap(const State& x, const Eigen::Vector3d& p_lidar) {
  return x.R_map_imu * (x.R_imu_lidar * p_lidar + x.p_imu_lidar) + x.p_map_imu;
}

double pointToPlaneDistance(const State& x, const Eigen::Vector3d& p_lidar, const MapPlane& plane) {
  return plane.normal.dot(pointInMap(x, p_lidar) - plane.point);
}

PlaneJacobian pointToPlaneJacobian(const State& x, const Eigen::Vector3d& p_lidar, const MapPlane& plane) {
  const Eigen::Vector3d p_imu = x.R_imu_lidar * p_lidar + x.p_imu_lidar;
  const Eigen::RowVector3d u = plane.normal.transpose();
  PlaneJacobian J;
  J.segment<3>(0) = -u * x.R_map_imu * hat(p_imu);                      // d/d dtheta
  J.segment<3>(3) = u;                                                  // d/d dp
  J.segment<3>(6) = -u * x.R_map_imu * x.R_imu_lidar * hat(p_lidar);    // d/d dtheta_IL
  J.segment<3>(9) = u * x.R_map_imu;                                    // d/d dp_IL
  return J;
}

}  // namespace duloc::core
