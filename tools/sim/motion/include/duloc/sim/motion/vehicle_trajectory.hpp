// The motion of one vehicle over [0, duration]: pose, velocity, acceleration, angular velocity
// and angular acceleration of its body (= `lidar`) frame, as LiDAR, IMU and ground truth read it.
//
// Why a grid: the planned motion (route, speed profile, ground contact) is costly to evaluate
// and its roll/pitch derivatives are only known numerically. It is therefore sampled once on a
// uniform grid (RouteParams::grid_rate_hz) as six channels x, y, z, yaw, pitch, roll with their
// first and second time derivatives, and interpolated by quintic Hermite polynomials. The
// interpolant is the truth: C2 in position and angles, and velocity, acceleration, w and alpha
// are its exact derivatives, so an IMU synthesised from at() integrates back to the poses of at()
// (up to the integrator's own error). at() is O(1): one cell lookup and six polynomial evaluations.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "duloc/common/logger.hpp"
#include "duloc/sim/lane_graph.hpp"
#include "duloc/sim/motion/motion_params.hpp"
#include "duloc/sim/motion/quintic_hermite.hpp"
#include "duloc/sim/motion/route.hpp"
#include "duloc/sim/terrain.hpp"
#include "duloc/sim/vehicle_rig.hpp"

namespace duloc::sim {

/// Kinematic state of the body frame at one time.
struct BodyState {
  Eigen::Isometry3d T_map_body = Eigen::Isometry3d::Identity();
  Eigen::Vector3d v_map = Eigen::Vector3d::Zero();  ///< velocity of the body origin in map [m/s]
  Eigen::Vector3d a_map = Eigen::Vector3d::Zero();  ///< its acceleration in map, no gravity [m/s^2]
  Eigen::Vector3d w_body =
      Eigen::Vector3d::Zero();  ///< angular velocity w.r.t. map, in body [rad/s]
  Eigen::Vector3d alpha_body = Eigen::Vector3d::Zero();  ///< d(w_body)/dt, in body [rad/s^2]
};

/// A stop as it happens in time: the vehicle is at rest (speed exactly 0) over [begin_s, end_s].
struct TimedStop {
  double begin_s = 0.0;  ///< [s]
  double end_s = 0.0;    ///< [s]
  int node = -1;
};

class VehicleTrajectory {
 public:
  /// Channel order of a grid sample.
  enum Channel { kX = 0, kY, kZ, kYaw, kPitch, kRoll, kChannels };
  using Sample = std::array<Jet, kChannels>;

  VehicleTrajectory() = default;
  /// Samples at t = i / rate_hz for i = 0..samples.size()-1; must cover duration_s.
  VehicleTrajectory(std::vector<Sample> samples, double rate_hz, double duration_s);

  double duration() const { return duration_; }
  /// Full state at t in [0, duration]; throws std::out_of_range outside.
  BodyState at(double t_s) const;
  /// Pose only (cheaper), same range and values as at(t).T_map_body.
  Eigen::Isometry3d poseAt(double t_s) const;

  /// Route information (set by the planner; empty for a hand-made trajectory). The nodes are
  /// those planned, a few of which lie beyond what the drive reaches within the duration.
  const std::vector<int>& routeNodes() const { return route_nodes_; }
  const std::vector<TimedStop>& stops() const { return stops_; }
  double routeLength() const { return route_length_; }
  void setRouteInfo(std::vector<int> nodes, std::vector<TimedStop> stops, double length);

 private:
  std::size_t cell(double t_s, double& u) const;

  std::vector<Sample> samples_;
  double rate_hz_ = 100.0;
  double step_ = 0.01;
  double duration_ = 0.0;
  std::vector<int> route_nodes_;
  std::vector<TimedStop> stops_;
  double route_length_ = 0.0;
};

/// Plans a random drive of duration_s seconds from start_node (see planRoute and SpeedProfile):
/// at rest for route.initial_rest_s, then along the lanes with stops, body on the terrain with
/// its origin rig.body.lidar_height above the ground, yaw along the path. Deterministic for a
/// seed. Throws std::invalid_argument for bad parameters, graph or start node.
VehicleTrajectory planVehicleTrajectory(const LaneGraph& graph, const Terrain& terrain,
                                        const VehicleRig& rig, const MotionLimits& limits,
                                        double duration_s, std::uint64_t seed, int start_node,
                                        const RouteParams& route = RouteParams{},
                                        const Logger& logger = Logger{});

/// Same for any body (traffic): origin body.lidar_height above the ground.
VehicleTrajectory planBodyTrajectory(const LaneGraph& graph, const Terrain& terrain,
                                     const VehicleBody& body, const MotionLimits& limits,
                                     double duration_s, std::uint64_t seed, int start_node,
                                     const RouteParams& route = RouteParams{},
                                     const Logger& logger = Logger{});

}  // namespace duloc::sim
