// The IMU and the poses agree: strapdown integration of the noise-free, bias-free IMU from the
// true initial state reproduces the ground truth T_map_imu. The estimator relies on this.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/common/angles.hpp"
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
NavState step(const NavState& x, const ImuSample& s0, const ImuSample& s1, double dt,
              const Eigen::Vector3d& g) {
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

struct StrapdownError {
  double position_m = 0.0;
  double angle_deg = 0.0;
  double max_speed = 0.0;
};

/// Integrates the noiseless IMU over [start, start + window] from the true state at start and
/// returns the largest deviation from the ground truth.
StrapdownError integrateAgainstTruth(const VehicleTrajectory& traj, const VehicleRig& rig,
                                     double start_s, double window) {
  const StampNs t0 = 0;
  ImuSimulator sim(traj, rig, ImuSimulatorParams{}, 1, t0);
  sim.generateUntil(start_s - 1e-6);
  const std::vector<ImuSample> samples = sim.generateUntil(start_s + window + 1e-6);
  EXPECT_EQ(samples.size(), static_cast<std::size_t>(std::lround(window * 100.0)) + 1);
  EXPECT_EQ(samples.front().stamp, fromSeconds(start_s));
  const GroundTruthOdom start = groundTruthAt(traj, rig.T_lidar_imu, t0, start_s);
  NavState x;
  x.R = start.pose.orientation.toRotationMatrix();
  x.p = start.pose.position;
  x.v = x.R * start.v_imu;
  const double dt = 0.01;
  StrapdownError error;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    x = step(x, samples[i - 1], samples[i], dt, standardGravity());
    const GroundTruthOdom truth =
        groundTruthAt(traj, rig.T_lidar_imu, t0, toSeconds(samples[i].stamp));
    error.position_m = std::max(error.position_m, (x.p - truth.pose.position).norm());
    error.angle_deg = std::max(
        error.angle_deg,
        radToDeg(Eigen::AngleAxisd(truth.pose.orientation.toRotationMatrix().transpose() * x.R)
                     .angle()));
    error.max_speed = std::max(error.max_speed, truth.v_imu.norm());
  }
  return error;
}

VehicleRig noiselessRig() {
  VehicleRig rig;
  // A mount with a lever arm and a rotation, so both enter the check.
  rig.T_lidar_imu.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()))
                                 .toRotationMatrix();
  rig.imu.gyro_noise_density = rig.imu.accel_noise_density = 0.0;
  rig.imu.gyro_bias_random_walk = rig.imu.accel_bias_random_walk = 0.0;
  rig.imu.gyro_initial_bias_sigma = rig.imu.accel_initial_bias_sigma = 0.0;
  return rig;
}

TEST(Strapdown, NoiselessImuReproducesGroundTruth) {
  const LaneGraph graph = testing::gridGraph(5, 5, 60.0);
  const Terrain terrain = testing::portTerrain(3);
  const VehicleRig rig = noiselessRig();
  const double duration = 200.0;
  const VehicleTrajectory traj =
      planVehicleTrajectory(graph, terrain, rig, MotionLimits{}, duration, 17, 6);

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
  const StrapdownError error = integrateAgainstTruth(traj, rig, best_start, window);
  std::printf(
      "strapdown over %.0f s from t = %.0f s (turn %.0f deg, max speed %.1f m/s): position %.2e m, "
      "attitude %.2e deg\n",
      window, best_start, radToDeg(best_turn), error.max_speed, error.position_m, error.angle_deg);
  EXPECT_GT(error.max_speed, 3.0);
  EXPECT_LT(error.position_m, 0.03);
  EXPECT_LT(error.angle_deg, 0.1);
}

// With suspension, rails and rough pavement the IMU still integrates to the true poses: the
// body motion's derivatives are those of the trajectory the truth is read from.
TEST(Strapdown, NoiselessImuReproducesGroundTruthOverRailsAndRoughPavement) {
  const LaneGraph graph = testing::gridGraph(5, 5, 60.0);
  const Terrain terrain = testing::portTerrain(3);
  const VehicleRig rig = noiselessRig();
  RouteParams route;
  route.body_motion.enabled = true;
  route.body_motion.road =
      RoadSurface({RoadRail{{-10.0, 30.0}, {250.0, 30.0}}, RoadRail{{-10.0, 90.0}, {250.0, 90.0}}},
                  PavementParams{});
  const double duration = 200.0;
  const VehicleTrajectory traj =
      planVehicleTrajectory(graph, terrain, rig, MotionLimits{}, duration, 17, 6, route);
  // The first rail crossing at speed: the window starts 3 s before it.
  double crossing = -1.0;
  for (double t = 0.0; t < duration && crossing < 0.0; t += 0.01) {
    const BodyState s = traj.at(t);
    const double y = s.T_map_body.translation().y();
    if ((std::abs(y - 30.0) < 0.05 || std::abs(y - 90.0) < 0.05) && s.v_map.norm() > 2.0)
      crossing = t;
  }
  ASSERT_GT(crossing, 3.0) << "the drive should cross a rail";
  const double window = 15.0;
  const double start = std::min(std::floor(crossing - 3.0), duration - window);
  const StrapdownError error = integrateAgainstTruth(traj, rig, start, window);
  std::printf(
      "strapdown over rails from t = %.0f s (crossing at %.2f s): position %.2e m, attitude %.2e "
      "deg\n",
      start, crossing, error.position_m, error.angle_deg);
  EXPECT_LT(error.position_m, 0.03);
  EXPECT_LT(error.angle_deg, 0.1);
}

}  // namespace
}  // namespace duloc::sim
