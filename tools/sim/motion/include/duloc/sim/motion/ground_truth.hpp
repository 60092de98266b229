// Ground truth of a simulated vehicle in the project's trajectory frame, T_map_imu, and the
// rough initial pose an operator or a coarse GNSS would hand the estimator.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "duloc/common/angles.hpp"
#include "duloc/common/sensor_data.hpp"
#include "duloc/common/time.hpp"
#include "duloc/common/trajectory.hpp"
#include "duloc/sim/motion/vehicle_trajectory.hpp"

namespace duloc::sim {

/// T_map_imu = T_map_body * T_lidar_imu at t_s, with the IMU's velocity and angular velocity
/// in the imu frame; stamped t0_ns + t_s.
GroundTruthOdom groundTruthAt(const VehicleTrajectory& trajectory,
                              const Eigen::Isometry3d& T_lidar_imu, StampNs t0_ns, double t_s);

/// groundTruthAt at k / rate_hz for every k with k / rate_hz in [0, duration]. Throws
/// std::invalid_argument for a non-positive rate.
std::vector<GroundTruthOdom> sampleGroundTruth(const VehicleTrajectory& trajectory,
                                               const Eigen::Isometry3d& T_lidar_imu, StampNs t0_ns,
                                               double rate_hz = 50.0);

/// The poses alone, e.g. for writing a TUM file.
Trajectory toTrajectory(const std::vector<GroundTruthOdom>& odometry);

/// One standard deviation of each component of the initial pose error.
struct InitialPoseNoise {
  double sigma_x = 0.5;                ///< [m]
  double sigma_y = 0.5;                ///< [m]
  double sigma_z = 0.2;                ///< [m]
  double sigma_roll = degToRad(1.0);   ///< [rad]
  double sigma_pitch = degToRad(1.0);  ///< [rad]
  double sigma_yaw = degToRad(2.0);    ///< [rad]
};

/// The true T_map_imu at t = 0 perturbed by Gaussian errors of `noise` (deterministic for a
/// seed): position by (dx, dy, dz) in map, orientation by Exp(droll, dpitch, dyaw) applied about
/// the fixed map axes (R = Exp(d) * R_true), the ROS PoseWithCovariance convention. The
/// covariance is diag(sigma^2) in the order x y z roll pitch yaw. Stamped t0_ns.
InitialPose makeInitialPose(const VehicleTrajectory& trajectory,
                            const Eigen::Isometry3d& T_lidar_imu, StampNs t0_ns,
                            const InitialPoseNoise& noise, std::uint64_t seed);

}  // namespace duloc::sim
