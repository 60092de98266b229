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

// Largest values of the limited quantities along a drive, from the horizontal motion.
struct Extremes {
  double distance = 0.0, speed = 0.0, accel = 0.0, decel = 0.0, lateral = 0.0, curvature = 0.0;
  double curvature_change = 0.0, jerk = 0.0;
};

Extremes measure(const VehicleTrajectory& traj) {
  Extremes e;
  const double dt = 0.005;
  double previous_along = 0.0;
  double previous_curvature = 0.0;
  bool previous_moving = false;
  Eigen::Vector2d previous_p = traj.at(0.0).T_map_body.translation().head<2>();
  for (double t = 0.0; t <= traj.duration(); t += dt) {
    const BodyState s = traj.at(t);
    const Eigen::Vector2d v = s.v_map.head<2>();
    const Eigen::Vector2d a = s.a_map.head<2>();
    const double speed = v.norm();
    e.speed = std::max(e.speed, speed);
    const Eigen::Vector2d p = s.T_map_body.translation().head<2>();
    e.distance += (p - previous_p).norm();
    previous_p = p;
    // Along-track acceleration is d2s/dt2 (0 at rest), its derivative the longitudinal jerk.
    const double along = speed > 1e-9 ? a.dot(v / speed) : a.norm();
    if (t > 0.0) e.jerk = std::max(e.jerk, std::abs(along - previous_along) / dt);
    previous_along = along;
    if (speed > 0.3) {
      const Eigen::Vector2d dir = v / speed;
      const double lateral = dir.x() * a.y() - dir.y() * a.x();
      e.accel = std::max(e.accel, along);
      e.decel = std::max(e.decel, -along);
      e.lateral = std::max(e.lateral, std::abs(lateral));
      const double curvature = lateral / (speed * speed);
      e.curvature = std::max(e.curvature, std::abs(curvature));
      if (previous_moving) {
        e.curvature_change =
            std::max(e.curvature_change, std::abs(curvature - previous_curvature) / dt);
      }
      previous_curvature = curvature;
    }
    previous_moving = speed > 0.3;
  }
  std::printf(
      "drive of %.0f s: %.0f m, max speed %.3f m/s, accel %.3f, decel %.3f, lateral %.3f m/s^2, "
      "curvature %.5f 1/m, its change %.4f 1/(m s), jerk %.3f m/s^3\n",
      traj.duration(), e.distance, e.speed, e.accel, e.decel, e.lateral, e.curvature,
      e.curvature_change, e.jerk);
  return e;
}

void expectWithinLimits(const Extremes& e, const MotionLimits& limits) {
  EXPECT_LE(e.speed, limits.max_speed + 1e-6);
  EXPECT_LE(e.accel, limits.max_accel + 1e-3);
  EXPECT_LE(e.decel, limits.max_decel + 1e-3);
  EXPECT_LE(e.lateral, limits.max_lateral_accel + 1e-3);
  EXPECT_LE(e.curvature, 1.0 / limits.min_turn_radius * 1.001);
  EXPECT_LE(e.jerk, limits.max_jerk);
  EXPECT_LE(e.curvature_change, limits.max_curvature_change * 1.01);
}

TEST(VehicleTrajectory, KinematicLimitsOverALongDrive) {
  const Drive d;
  const VehicleTrajectory traj =
      planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 900.0, 42, 8);
  const Extremes e = measure(traj);
  expectWithinLimits(e, d.limits);
  EXPECT_GT(e.distance, 1500.0) << "the vehicle should drive most of the time";
  EXPECT_GT(e.speed, 0.95 * d.limits.max_speed);
  EXPECT_GT(e.curvature, 0.9 / d.limits.min_turn_radius) << "the drive should take corners";
}

TEST(VehicleTrajectory, SharpTransitionsOnShortLanesSlowTheSteering) {
  Drive d;
  d.graph = testing::ladderGraph();
  const VehicleTrajectory traj =
      planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 600.0, 4, 1);
  const Extremes e = measure(traj);
  expectWithinLimits(e, d.limits);
  // With the preferred transitions d(curvature)/dt stays near 0.035 1/(m s); the connectors'
  // sharper ones reach the steering limit.
  EXPECT_GT(e.curvature_change, 0.5 * d.limits.max_curvature_change);
  EXPECT_GT(e.distance, 1000.0);
}

TEST(VehicleTrajectory, StaysOnLanesAndStops) {
  Drive d;
  d.route.stop_probability = 0.5;
  const double duration = 600.0;
  const VehicleTrajectory traj =
      planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, duration, 3, 0, d.route);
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
  for (double t = 0.0; t <= d.route.initial_rest_s; t += 0.1)
    EXPECT_LT(traj.at(t).v_map.norm(), 1e-12);
  EXPECT_GT(traj.at(d.route.initial_rest_s + 2.0).v_map.norm(), 0.1);
}

TEST(VehicleTrajectory, DerivativesAreThoseOfThePose) {
  const Drive d;
  const VehicleTrajectory traj =
      planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 200.0, 9, 12);
  const double h = 1e-4;
  for (double t = 1.0; t < 199.0; t += 0.737) {
    const BodyState s = traj.at(t);
    const BodyState before = traj.at(t - h);
    const BodyState after = traj.at(t + h);
    const Eigen::Vector3d v_num =
        (after.T_map_body.translation() - before.T_map_body.translation()) / (2 * h);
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
  // On a plane z = gx x + gy y the body must tilt exactly with the plane and ride lidar_height
  // above it.
  TerrainParams plane;
  plane.grade_x = 0.02;
  plane.grade_y = -0.03;
  plane.undulation_amplitude = 0.0;
  Drive d;
  d.terrain = Terrain(plane, 1);
  const VehicleTrajectory traj =
      planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 300.0, 5, 7);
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
  const VehicleTrajectory traj =
      planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 300.0, 5, 7);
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
  const VehicleTrajectory a =
      planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 120.0, 77, 3);
  const VehicleTrajectory b =
      planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 120.0, 77, 3);
  const VehicleTrajectory c =
      planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 120.0, 78, 3);
  double max_difference = 0.0;
  for (double t = 0.0; t <= 120.0; t += 0.37) {
    EXPECT_TRUE(a.poseAt(t).matrix() == b.poseAt(t).matrix()) << t;
    max_difference =
        std::max(max_difference, (a.poseAt(t).translation() - c.poseAt(t).translation()).norm());
  }
  EXPECT_GT(max_difference, 5.0);
  EXPECT_EQ(a.routeNodes(), b.routeNodes());
}

TEST(VehicleTrajectory, RangeIsChecked) {
  const Drive d;
  const VehicleTrajectory traj =
      planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 10.0, 1, 0);
  EXPECT_NO_THROW(traj.at(0.0));
  EXPECT_NO_THROW(traj.at(10.0));
  EXPECT_THROW(traj.at(10.01), std::out_of_range);
  EXPECT_THROW(traj.poseAt(-0.01), std::out_of_range);
  EXPECT_THROW(planVehicleTrajectory(d.graph, d.terrain, d.rig, d.limits, 0.0, 1, 0),
               std::invalid_argument);
}

}  // namespace
}  // namespace duloc::sim
