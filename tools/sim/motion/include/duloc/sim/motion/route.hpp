// A random drive on the lane graph: the node sequence (no immediate U-turns), the rounded path
// through it and the stops on the way. Also picks distinct start nodes for several vehicles.
#pragma once

#include <cstdint>
#include <vector>

#include "duloc/common/logger.hpp"
#include "duloc/sim/lane_graph.hpp"
#include "duloc/sim/motion/motion_params.hpp"
#include "duloc/sim/motion/path.hpp"

namespace duloc::sim {

/// A dwell on the route, e.g. under a quay crane.
struct RouteStop {
  double s = 0.0;        ///< arc length of the stop on the path [m]
  double dwell_s = 0.0;  ///< [s]
  int node = -1;         ///< the node the stop belongs to (at it, or just before its corner)
};

struct Route {
  Path path;
  std::vector<int> nodes;        ///< visited nodes in order, starting with the start node
  std::vector<RouteStop> stops;  ///< sorted by s
  bool dead_end = false;         ///< true if the graph ended the route before min_length
};

/// Plans a route of at least min_length metres from start_node: at each node a uniformly
/// random next node other than the one just left, among those whose rounded corner fits the
/// lanes (radius limits.min_turn_radius; transitions as mild as the edge lengths allow, from
/// limits.curvature_rate up to limits.max_curvature_rate; offset <= lane_width / 2 - lane_margin)
/// and from which some way on exists for a few more nodes. When nothing qualifies it takes the
/// corner with the least lane offset (logged as a warning), or ends the route (dead_end).
/// Stops lie at the node, or just before its corner. Throws std::invalid_argument for a
/// malformed graph or start node.
Route planRoute(const LaneGraph& graph, const MotionLimits& limits, const RouteParams& params,
                double min_length, std::uint64_t seed, int start_node,
                const Logger& logger = Logger{});

/// `count` distinct nodes that have at least one lane, none in `excluded`, at least
/// min_separation_m apart where the graph allows (closer ones are taken only when needed).
/// Throws std::invalid_argument if fewer than `count` such nodes exist.
std::vector<int> chooseStartNodes(const LaneGraph& graph, int count, std::uint64_t seed,
                                  const std::vector<int>& excluded = {},
                                  double min_separation_m = 25.0);

/// Throws std::invalid_argument naming the edge whose node index is out of range or whose
/// two ends coincide.
void validateLaneGraph(const LaneGraph& graph);

}  // namespace duloc::sim
