// Other traffic of the port: IGVs and trucks driving the lanes with the same kinematics as the
// simulated vehicles, for the LiDAR to see. Each actor is a box; its frame `box` has its origin at
// the box centre (mid-height above the ground), x forward, y left, z up along the ground normal.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "duloc/common/logger.hpp"
#include "duloc/sim/lane_graph.hpp"
#include "duloc/sim/motion/motion_params.hpp"
#include "duloc/sim/motion/vehicle_trajectory.hpp"
#include "duloc/sim/terrain.hpp"

namespace duloc::sim {

enum class ActorKind { kIgv, kTruck };

const char* actorKindName(ActorKind kind);

struct TrafficActor {
  ActorKind kind = ActorKind::kIgv;
  std::string name;                                ///< "igv03", "truck01": kind and index
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< length, width, height [m]
  int start_node = -1;
  VehicleTrajectory trajectory;  ///< of the `box` frame

  /// Pose of the box centre; t in [0, duration] (std::out_of_range outside).
  Eigen::Isometry3d T_map_box(double t_s) const { return trajectory.poseAt(t_s); }
};

struct TrafficParams {
  double truck_fraction = 0.4;  ///< share of trucks among the actors [0..1]
  Eigen::Vector3d igv_size = Eigen::Vector3d(15.0, 3.0, 1.7);  ///< [m]
  Eigen::Vector3d truck_size =
      Eigen::Vector3d(16.5, 2.5, 4.0);  ///< tractor + trailer as one box [m]
  MotionLimits igv_limits;
  MotionLimits truck_limits;
  RouteParams route;                     ///< stops and sampling of every actor
  double min_start_separation_m = 25.0;  ///< between start nodes where the graph allows [m]
};

/// `count` actors on distinct start nodes, none in excluded_nodes (e.g. the simulated vehicles'
/// start nodes), each on its own random route over [0, duration_s]. Deterministic for a seed.
/// Throws std::invalid_argument if the graph has too few free nodes or a parameter is bad.
std::vector<TrafficActor> planTraffic(const LaneGraph& graph, const Terrain& terrain, int count,
                                      double duration_s, std::uint64_t seed,
                                      const TrafficParams& params = TrafficParams{},
                                      const std::vector<int>& excluded_nodes = {},
                                      const Logger& logger = Logger{});

}  // namespace duloc::sim
