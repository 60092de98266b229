// The ideal (noise-free, bias-free) reading of an IMU mounted at T_lidar_imu on a moving body.
#pragma once

#include <Eigen/Geometry>

#include "duloc/common/sensor_data.hpp"
#include "duloc/sim/motion/vehicle_trajectory.hpp"

namespace duloc::sim {

/// Standard gravity in `map` (z up) [m/s^2].
inline Eigen::Vector3d standardGravity() { return Eigen::Vector3d(0.0, 0.0, -9.80665); }

/// Angular velocity w_imu = R_lidar_imu^T w_body and specific force
/// f_imu = R_map_imu^T (a_imu_map - g_map) with the lever arm r = p_lidar_imu:
/// a_imu_map = a_map + R_map_body (alpha_body x r + w_body x (w_body x r)). Stamp left 0.
ImuSample idealImu(const BodyState& body, const Eigen::Isometry3d& T_lidar_imu,
                   const Eigen::Vector3d& gravity_map);

}  // namespace duloc::sim
