// The IMU and the poses agree: strapdown integration of the noise-free, bias-free IMU from the
// true initial state reproduces the ground truth T_map_imu. The estimator relies on this.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/sim/motion/ground_truth.hpp"
#include "duloc/sim/motion/imu_model.hpp"
#include "duloc/sim/motion/imu_simulator.hpp"
#include "motion_test_scenes.hpp"

namespace duloc::sim {
namespace {

Eigen::Matrix3d expSo3(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

struct NavState {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
};

// One step between two samples: trapezoidal rate with coning term, trapezoidal acceleration,
// position exact for acceleration linear in time.
NavState step(const NavState& x, const ImuSample& s0, const ImuSample& s1, double dt, const Eigen::Vector3d& g) {
  NavState y;
  const Eigen::Vector3d dtheta = 0.5 * (s0.angular_velocity + s1.angular_velocity) * dt +
                                 s0.angular_velocity.cross(s1.angular_velocity) * dt * dt / 12.0;
  y.R = x.R * expSo3(dtheta);
  const Eigen::Vector3d a0 = x.R * s0.linear_acceleration + g;
  const Eigen::Vector3d a1 = y.R * s1.linear_acceleration + g;
  y.p = x.p + x.v * dt + dt * dt * (2.0 * a0 + a1) / 6.0;
  y.v = x.v + 0.5 * (a0 + a1) * dt;
  return y;
}

TEST(Strapdown, NoiselessImuReproducesGroundTruth) {
  const LaneGraph graph = testing::gridGraph(5, 5, 60.0);
  const Terrain terrain = testing::portTerrain(3);
  VehicleRig rig;
  // A mount with a lever arm and a rotation, so both enter the check.
  rig.T_lidar_imu.linear() =
      (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  rig.imu.gyro_noise_density = rig.imu.accel_noise_density = 0.0;
  rig.imu.gyro_bias_random_walk = rig.imu.accel_bias_random_walk = 0.0;
  rig.imu.gyro_initial_bias_sigma = rig.imu.accel_initial_bias_sigma = 0.0;
  const double duration = 200.0;
  const VehicleTrajectory traj = planVehicleTrajectory(graph, terrain, rig, MotionLimits{}, duration, 17, 6);

  // The 20 s window with the largest heading change, so it holds turns and speed changes.
  const double window = 20.0;
  double best_start = 0.0;
  double best_turn = -1.0;
  for (double t = 0.0; t + window <= duration; t += 1.0) {
    double turn = 0.0;
    for (double u = t; u < t + window; u += 0.1) turn += std::abs(traj.at(u).w_body.z()) * 0.1;
    if (turn > best_turn) {
      best_turn = turn;
      best_start = t;
    }
  }
  ASSERT_GT(best_turn, M_PI / 2.0) << "the window should contain at least one corner";

  const StampNs t0 = 0;
  ImuSimulator sim(traj, rig, ImuSimulatorParams{}, 1, t0);
  sim.generateUntil(best_start - 1e-6);
  const std::vector<ImuSample> samples = sim.generateUntil(best_start + window + 1e-6);
  ASSERT_EQ(samples.size(), 2001u);
  ASSERT_EQ(samples.front().stamp, fromSeconds(best_start));

  const GroundTruthOdom start = groundTruthAt(traj, rig.T_lidar_imu, t0, best_start);
  NavState x;
  x.R = start.pose.orientation.toRotationMatrix();
  x.p = start.pose.position;
  x.v = x.R * start.v_imu;
  const double dt = 0.01;
  double max_position_error = 0.0;
  double max_angle_error = 0.0;
  double max_speed = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    x = step(x, samples[i - 1], samples[i], dt, standardGravity());
    const GroundTruthOdom truth = groundTruthAt(traj, rig.T_lidar_imu, t0, toSeconds(samples[i].stamp));
    max_position_error = std::max(max_position_error, (x.p - truth.pose.position).norm());
    max_angle_error = std::max(max_angle_error,
                               Eigen::AngleAxisd(truth.pose.orientation.toRotationMatrix().transpose() * x.R).angle());
    max_speed = std::max(max_speed, truth.v_imu.norm());
  }
  std::printf("strapdown over %.0f s from t = %.0f s (turn %.0f deg, max speed %.1f m/s): position %.2e m, "
              "attitude %.2e deg\n",
              window, best_start, best_turn * 180.0 / M_PI, max_speed, max_position_error,
              max_angle_error * 180.0 / M_PI);
  EXPECT_GT(max_speed, 3.0);
  EXPECT_LT(max_position_error, 0.03);
  EXPECT_LT(max_angle_error * 180.0 / M_PI, 0.1);
}

}  // namespace
}  // namespace duloc::sim
