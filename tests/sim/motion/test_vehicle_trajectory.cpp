// The planned vehicle motion: kinematic limits over a long drive, lanes, stops, terrain
// following, internal consistency of the derivatives, determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/sim/motion/vehicle_trajectory.hpp"
#include "motion_test_scenes.hpp"

namespace duloc::sim {
namespace {

using testing::distanceToLanes;
using testing::gridGraph;

struct Drive {
  LaneGraph graph = gridGraph(6, 5, 70.0);
  Terrain terrain = testing::portTerrain();
  VehicleRig rig;
  MotionLimits limits;
  RouteParams route;
};

Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

TEST(VehicleTrajectory, KinematicLimitsOverALongDrive) {
  const Drive d;
  const double duration = 900.0;
  const VehicleTrajectory traj = planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, duration, 42, 8);
  double max_speed = 0.0, max_accel = 0.0, max_decel = 0.0, max_lat = 0.0, max_curv = 0.0, max_jerk = 0.0;
  double distance = 0.0;
  const double dt = 0.005;
  double previous_along = 0.0;
  Eigen::Vector2d previous_p = traj.at(0.0).T_map_body.translation().head<2>();
  for (double t = 0.0; t <= duration; t += dt) {
    const BodyState s = traj.at(t);
    const Eigen::Vector2d v = s.v_map.head<2>();
    const Eigen::Vector2d a = s.a_map.head<2>();
    const double speed = v.norm();
    max_speed = std::max(max_speed, speed);
    const Eigen::Vector2d p = s.T_map_body.translation().head<2>();
    distance += (p - previous_p).norm();
    previous_p = p;
    // Along-track acceleration is d2s/dt2 (0 at rest), its derivative the longitudinal jerk.
    const double along = speed > 1e-9 ? a.dot(v / speed) : a.norm();
    if (t > 0.0) max_jerk = std::max(max_jerk, std::abs(along - previous_along) / dt);
    previous_along = along;
    if (speed > 0.3) {
      const Eigen::Vector2d dir = v / speed;
      const double lateral = dir.x() * a.y() - dir.y() * a.x();
      max_accel = std::max(max_accel, along);
      max_decel = std::max(max_decel, -along);
      max_lat = std::max(max_lat, std::abs(lateral));
      max_curv = std::max(max_curv, std::abs(lateral) / (speed * speed));
    }
  }
  RecordProperty("distance_m", std::to_string(distance));
  std::printf("drive of %.0f s: %.0f m, max speed %.3f m/s, accel %.3f, decel %.3f, lateral %.3f m/s^2, "
              "curvature %.5f 1/m, jerk %.3f m/s^3\n",
              duration, distance, max_speed, max_accel, max_decel, max_lat, max_curv, max_jerk);
  EXPECT_GT(distance, 1500.0) << "the vehicle should drive most of the time";
  EXPECT_LE(max_speed, d.limits.max_speed + 1e-6);
  EXPECT_GT(max_speed, 0.95 * d.limits.max_speed);
  EXPECT_LE(max_accel, d.limits.max_accel + 1e-3);
  EXPECT_LE(max_decel, d.limits.max_decel + 1e-3);
  EXPECT_LE(max_lat, d.limits.max_lateral_accel + 1e-3);
  EXPECT_LE(max_curv, 1.0 / d.limits.min_turn_radius * 1.001);
  EXPECT_GT(max_curv, 0.9 / d.limits.min_turn_radius) << "the drive should take corners";
  EXPECT_LE(max_jerk, d.limits.max_jerk);
}

TEST(VehicleTrajectory, StaysOnLanesAndStops) {
  Drive d;
  d.route.stop_probability = 0.5;
  const double duration = 600.0;
  const VehicleTrajectory traj = planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, duration, 3, 0, d.route);
  double worst = 0.0;
  for (double t = 0.0; t <= duration; t += 0.05) {
    worst = std::max(worst, distanceToLanes(d.graph, traj.poseAt(t).translation().head<2>()));
  }
  EXPECT_LT(worst, 0.5 * d.graph.lane_width);
  ASSERT_FALSE(traj.stops().empty());
  for (const TimedStop& stop : traj.stops()) {
    EXPECT_GE(stop.node, 0);
    const Eigen::Vector3d p0 = traj.poseAt(stop.begin_s).translation();
    for (double t = stop.begin_s; t <= stop.end_s; t += 0.25) {
      const BodyState s = traj.at(t);
      EXPECT_LT(s.v_map.norm(), 1e-9) << "moving at " << t << " s during a stop";
      EXPECT_LT((s.T_map_body.translation() - p0).norm(), 1e-9);
    }
  }
  // At rest at the start for initial_rest_s.
  for (double t = 0.0; t <= d.route.initial_rest_s; t += 0.1) EXPECT_LT(traj.at(t).v_map.norm(), 1e-12);
  EXPECT_GT(traj.at(d.route.initial_rest_s + 2.0).v_map.norm(), 0.1);
}

TEST(VehicleTrajectory, DerivativesAreThoseOfThePose) {
  const Drive d;
  const VehicleTrajectory traj = planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 200.0, 9, 12);
  const double h = 1e-4;
  for (double t = 1.0; t < 199.0; t += 0.737) {
    const BodyState s = traj.at(t);
    const BodyState before = traj.at(t - h);
    const BodyState after = traj.at(t + h);
    const Eigen::Vector3d v_num = (after.T_map_body.translation() - before.T_map_body.translation()) / (2 * h);
    const Eigen::Vector3d a_num = (after.v_map - before.v_map) / (2 * h);
    const Eigen::Matrix3d R = s.T_map_body.rotation();
    const Eigen::Vector3d w_num =
        vee(R.transpose() * (after.T_map_body.rotation() - before.T_map_body.rotation()) / (2 * h));
    const Eigen::Vector3d alpha_num = (after.w_body - before.w_body) / (2 * h);
    EXPECT_LT((s.v_map - v_num).norm(), 1e-6) << t;
    EXPECT_LT((s.a_map - a_num).norm(), 1e-4) << t;
    EXPECT_LT((s.w_body - w_num).norm(), 1e-7) << t;
    EXPECT_LT((s.alpha_body - alpha_num).norm(), 1e-4) << t;
    EXPECT_TRUE(s.T_map_body.isApprox(traj.poseAt(t), 1e-12));
  }
}

TEST(VehicleTrajectory, SitsOnTheTerrain) {
  // On a plane z = gx x + gy y the body must tilt exactly with the plane and ride lidar_height above it.
  TerrainParams plane;
  plane.grade_x = 0.02;
  plane.grade_y = -0.03;
  plane.undulation_amplitude = 0.0;
  Drive d;
  d.terrain = Terrain(plane, 1);
  const VehicleTrajectory traj = planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 300.0, 5, 7);
  const Eigen::Vector3d n = Eigen::Vector3d(-plane.grade_x, -plane.grade_y, 1.0).normalized();
  for (double t = 0.0; t < 300.0; t += 1.3) {
    const Eigen::Isometry3d T = traj.poseAt(t);
    EXPECT_LT((T.rotation().col(2) - n).norm(), 1e-9) << t;
    // The contact point lies lidar_height below the origin along body z, on the ground.
    const Eigen::Vector3d contact = T.translation() - d.rig.body.lidar_height * T.rotation().col(2);
    EXPECT_NEAR(contact.z(), d.terrain.height(contact.x(), contact.y()), 1e-9) << t;
    // Yaw follows the direction of travel.
    const Eigen::Vector3d v = traj.at(t).v_map;
    if (v.norm() > 0.5) {
      EXPECT_LT((v.normalized() - T.rotation().col(0)).norm(), 1e-6) << t;
    }
  }
}

TEST(VehicleTrajectory, UndulationsTiltTheBodyByTheirSlope) {
  const Drive d;
  const VehicleTrajectory traj = planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 300.0, 5, 7);
  double max_tilt = 0.0;
  for (double t = 0.0; t < 300.0; t += 0.5) {
    const Eigen::Vector3d z = traj.poseAt(t).rotation().col(2);
    max_tilt = std::max(max_tilt, std::acos(std::min(1.0, z.z())));
  }
  // Grade ~0.45 % plus undulations of a few cm over tens of metres: a few tenths of a degree.
  EXPECT_GT(max_tilt, 0.002);
  EXPECT_LT(max_tilt, 0.03);
}

TEST(VehicleTrajectory, DeterministicForASeed) {
  const Drive d;
  const VehicleTrajectory a = planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 120.0, 77, 3);
  const VehicleTrajectory b = planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 120.0, 77, 3);
  const VehicleTrajectory c = planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 120.0, 78, 3);
  double max_difference = 0.0;
  for (double t = 0.0; t <= 120.0; t += 0.37) {
    EXPECT_TRUE(a.poseAt(t).matrix() == b.poseAt(t).matrix()) << t;
    max_difference = std::max(max_difference, (a.poseAt(t).translation() - c.poseAt(t).translation()).norm());
  }
  EXPECT_GT(max_difference, 5.0);
  EXPECT_EQ(a.routeNodes(), b.routeNodes());
}

TEST(VehicleTrajectory, RangeIsChecked) {
  const Drive d;
  const VehicleTrajectory traj = planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 10.0, 1, 0);
  EXPECT_NO_THROW(traj.at(0.0));
  EXPECT_NO_THROW(traj.at(10.0));
  EXPECT_THROW(traj.at(10.01), std::out_of_range);
  EXPECT_THROW(traj.poseAt(-0.01), std::out_of_range);
  EXPECT_THROW(planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 0.0, 1, 0), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::sim
