// Rigid-body kinematics of a point fixed in the body frame.
#include "duloc/sim/motion/imu_model.hpp"

namespace duloc::sim {

ImuSample idealImu(const BodyState& body, const Eigen::Isometry3d& T_lidar_imu,
                   const Eigen::Vector3d& gravity_map) {
  const Eigen::Matrix3d R_map_body = body.T_map_body.rotation();
  const Eigen::Matrix3d R_lidar_imu = T_lidar_imu.rotation();
  const Eigen::Vector3d& r = T_lidar_imu.translation();
  const Eigen::Vector3d& w = body.w_body;
  const Eigen::Vector3d a_imu_map =
      body.a_map + R_map_body * (body.alpha_body.cross(r) + w.cross(w.cross(r)));
  const Eigen::Matrix3d R_map_imu = R_map_body * R_lidar_imu;
  ImuSample sample;
  sample.angular_velocity = R_lidar_imu.transpose() * w;
  sample.linear_acceleration = R_map_imu.transpose() * (a_imu_map - gravity_map);
  return sample;
}

}  // namespace duloc::sim
