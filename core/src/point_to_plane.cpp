// Point-to-plane residual and Jacobian (paper eq. (6)), right perturbations as in eq. (3).
#include "duloc/core/point_to_plane.hpp"

#include <Eigen/Geometry>

namespace duloc::core {

Eigen::Vector3d pointInMap(const State& x, const Eigen::Vector3d& p_lidar) {
  return x.R_map_imu * (x.R_imu_lidar * p_lidar + x.p_imu_lidar) + x.p_map_imu;
}

double pointToPlaneDistance(const State& x, const Eigen::Vector3d& p_lidar, const MapPlane& plane) {
  return plane.normal.dot(pointInMap(x, p_lidar) - plane.point);
}

PlaneJacobian pointToPlaneJacobian(const State& x, const Eigen::Vector3d& p_lidar,
                                   const MapPlane& plane) {
  // With a = R_map_imu^T u and b = R_imu_lidar^T a, u^T R hat(v) = a^T hat(v) = -(v x a)^T: the
  // rotation columns are cross products (a few dozen flops, no 3x3 products per point).
  const Eigen::Vector3d p_imu = x.R_imu_lidar * p_lidar + x.p_imu_lidar;
  const Eigen::Vector3d a = x.R_map_imu.transpose() * plane.normal;
  const Eigen::Vector3d b = x.R_imu_lidar.transpose() * a;
  PlaneJacobian J;
  J.segment<3>(0) = p_imu.cross(a).transpose();  // d/d dtheta = -u^T R_map_imu hat(p_imu)
  J.segment<3>(3) = plane.normal.transpose();    // d/d dp
  J.segment<3>(6) =
      p_lidar.cross(b).transpose();  // d/d dtheta_IL = -u^T R_map_imu R_imu_lidar hat(p_lidar)
  J.segment<3>(9) = a.transpose();   // d/d dp_IL = u^T R_map_imu
  return J;
}

}  // namespace duloc::core
