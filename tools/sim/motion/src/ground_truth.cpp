// Ground truth sampling and the perturbed initial pose.
#include "duloc/sim/motion/ground_truth.hpp"

#include <fmt/format.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace duloc::sim {

GroundTruthOdom groundTruthAt(const VehicleTrajectory& trajectory,
                              const Eigen::Isometry3d& T_lidar_imu, StampNs t0_ns, double t_s) {
  const BodyState body = trajectory.at(t_s);
  const Eigen::Isometry3d T_map_imu = body.T_map_body * T_lidar_imu;
  const Eigen::Matrix3d R_lidar_imu = T_lidar_imu.rotation();
  const Eigen::Vector3d v_imu_map =
      body.v_map + body.T_map_body.rotation() * body.w_body.cross(T_lidar_imu.translation());
  GroundTruthOdom odom;
  odom.pose = StampedPose::fromTransform(t0_ns + fromSeconds(t_s), T_map_imu);
  odom.v_imu = T_map_imu.rotation().transpose() * v_imu_map;
  odom.w_imu = R_lidar_imu.transpose() * body.w_body;
  return odom;
}

std::vector<GroundTruthOdom> sampleGroundTruth(const VehicleTrajectory& trajectory,
                                               const Eigen::Isometry3d& T_lidar_imu, StampNs t0_ns,
                                               double rate_hz) {
  if (!(rate_hz > 0.0)) {
    throw std::invalid_argument(
        fmt::format("sampleGroundTruth: rate_hz must be > 0, got {}", rate_hz));
  }
  std::vector<GroundTruthOdom> out;
  for (std::int64_t k = 0;; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    if (t > trajectory.duration() + 1e-9) break;
    out.push_back(
        groundTruthAt(trajectory, T_lidar_imu, t0_ns, std::min(t, trajectory.duration())));
  }
  return out;
}

Trajectory toTrajectory(const std::vector<GroundTruthOdom>& odometry) {
  std::vector<StampedPose> poses;
  poses.reserve(odometry.size());
  for (const GroundTruthOdom& odom : odometry) poses.push_back(odom.pose);
  return Trajectory(std::move(poses));
}

InitialPose makeInitialPose(const VehicleTrajectory& trajectory,
                            const Eigen::Isometry3d& T_lidar_imu, StampNs t0_ns,
                            const InitialPoseNoise& noise, std::uint64_t seed) {
  const Eigen::Matrix<double, 6, 1> sigma =
      (Eigen::Matrix<double, 6, 1>() << noise.sigma_x, noise.sigma_y, noise.sigma_z,
       noise.sigma_roll, noise.sigma_pitch, noise.sigma_yaw)
          .finished();
  if (!((sigma.array() >= 0.0).all() && sigma.allFinite())) {
    throw std::invalid_argument("InitialPoseNoise: every sigma must be >= 0 and finite");
  }
  std::mt19937_64 rng(seed ^ 0x1417ULL);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Matrix<double, 6, 1> error;
  for (int i = 0; i < 6; ++i) error(i) = sigma(i) * normal(rng);
  const Eigen::Isometry3d T_true = trajectory.poseAt(0.0) * T_lidar_imu;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d rotation = error.tail<3>();
  const double angle = rotation.norm();
  const Eigen::Matrix3d R_error =
      angle > 0.0 ? Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix()
                  : Eigen::Matrix3d::Identity();
  T.linear() = R_error * T_true.rotation();
  T.translation() = T_true.translation() + error.head<3>();
  InitialPose pose;
  pose.pose = StampedPose::fromTransform(t0_ns, T);
  pose.covariance = sigma.array().square().matrix().asDiagonal();
  return pose;
}

}  // namespace duloc::sim
