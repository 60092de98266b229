// Route planning: a random walk over the lane graph that only takes corners which fit, turned
// into a path of lines and rounded corners.
#include "duloc/sim/motion/route.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "duloc/sim/motion/corner.hpp"

namespace duloc::sim {
namespace {

struct Candidate {
  int node = -1;
  CornerShape corner;
  bool fits = false;      // tangent lengths fit both edges
  bool in_lane = false;   // lane offset within the lane
  bool dead_end = false;  // the candidate node has no other lane
};

double signedAngle(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  return std::atan2(from.x() * to.y() - from.y() * to.x(), from.dot(to));
}

Eigen::Vector2d direction(const LaneGraph& graph, int a, int b) {
  const auto& nodes = graph.nodes;
  return (nodes[static_cast<std::size_t>(b)] - nodes[static_cast<std::size_t>(a)]).normalized();
}

double edgeLength(const LaneGraph& graph, int a, int b) {
  const auto& nodes = graph.nodes;
  return (nodes[static_cast<std::size_t>(b)] - nodes[static_cast<std::size_t>(a)]).norm();
}

std::vector<Candidate> candidates(const LaneGraph& graph, const MotionLimits& limits,
                                  const RouteParams& params, int from, int at, double used_tangent) {
  std::vector<Candidate> result;
  const double max_offset = 0.5 * graph.lane_width - params.lane_margin;
  for (int next : graph.neighbours(at)) {
    if (next == from) continue;
    Candidate c;
    c.node = next;
    const double turn = signedAngle(direction(graph, from, at), direction(graph, at, next));
    if (std::abs(turn) > M_PI - 1e-3) continue;  // a U-turn along a doubled edge
    c.corner = designCorner(turn, limits.min_turn_radius, limits.max_curvature_rate);
    c.fits = used_tangent + c.corner.tangent_length <= edgeLength(graph, from, at) &&
             c.corner.tangent_length <= edgeLength(graph, at, next);
    c.in_lane = c.corner.lane_offset <= max_offset;
    const auto onward = graph.neighbours(next);
    c.dead_end = std::all_of(onward.begin(), onward.end(), [at](int n) { return n == at; });
    result.push_back(c);
  }
  return result;
}

// Uniform among the best class: fitting, in lane and not a dead end; else fitting and in lane;
// else fitting with the smallest lane offset. nullopt-like -1 when nothing fits.
int pick(const std::vector<Candidate>& options, std::mt19937_64& rng, const Logger& logger, int at) {
  std::vector<int> good;
  std::vector<int> ok;
  int least_offset = -1;
  for (int i = 0; i < static_cast<int>(options.size()); ++i) {
    const Candidate& c = options[static_cast<std::size_t>(i)];
    if (!c.fits) continue;
    if (c.in_lane && !c.dead_end) good.push_back(i);
    if (c.in_lane) ok.push_back(i);
    if (least_offset < 0 ||
        c.corner.lane_offset < options[static_cast<std::size_t>(least_offset)].corner.lane_offset) {
      least_offset = i;
    }
  }
  const std::vector<int>& pool = !good.empty() ? good : ok;
  if (!pool.empty()) {
    std::uniform_int_distribution<std::size_t> index(0, pool.size() - 1);
    return pool[index(rng)];
  }
  if (least_offset >= 0) {
    logger.warn("corner at node {} leaves the lane by {:.2f} m (no other way on)", at,
                options[static_cast<std::size_t>(least_offset)].corner.lane_offset);
  }
  return least_offset;
}

void maybeStop(Route& route, const RouteParams& params, std::mt19937_64& rng, int node) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double draw = unit(rng);
  const double dwell = params.min_dwell_s + (params.max_dwell_s - params.min_dwell_s) * unit(rng);
  if (draw < params.stop_probability && route.path.length() > 0.0) {
    route.stops.push_back({route.path.length(), dwell, node});
  }
}

}  // namespace

void validateLaneGraph(const LaneGraph& graph) {
  const int count = static_cast<int>(graph.nodes.size());
  for (std::size_t i = 0; i < graph.edges.size(); ++i) {
    const auto [a, b] = graph.edges[i];
    if (a < 0 || b < 0 || a >= count || b >= count) {
      throw std::invalid_argument(fmt::format(
          "LaneGraph.edges[{}] = ({}, {}) names a node outside 0..{}", i, a, b, count - 1));
    }
    if (edgeLength(graph, a, b) < 1e-6) {
      throw std::invalid_argument(
          fmt::format("LaneGraph.edges[{}] = ({}, {}) has zero length", i, a, b));
    }
  }
  if (!(graph.lane_width > 0.0)) {
    throw std::invalid_argument(fmt::format("LaneGraph.lane_width must be > 0, got {}", graph.lane_width));
  }
}

Route planRoute(const LaneGraph& graph, const MotionLimits& limits, const RouteParams& params,
                double min_length, std::uint64_t seed, int start_node, const Logger& logger) {
  validateLaneGraph(graph);
  validate(limits);
  validate(params);
  if (start_node < 0 || start_node >= static_cast<int>(graph.nodes.size())) {
    throw std::invalid_argument(fmt::format("planRoute: start node {} is not in the lane graph ({} nodes)",
                                            start_node, graph.nodes.size()));
  }
  const std::vector<int> first = graph.neighbours(start_node);
  if (first.empty()) {
    throw std::invalid_argument(fmt::format("planRoute: start node {} has no lane", start_node));
  }
  std::mt19937_64 rng(seed ^ 0x5eedf00dULL);
  std::uniform_int_distribution<std::size_t> first_index(0, first.size() - 1);
  int from = start_node;
  int at = first[first_index(rng)];
  Route route;
  route.nodes = {start_node};
  route.path = Path(graph.nodes[static_cast<std::size_t>(from)], std::atan2(direction(graph, from, at).y(),
                                                                             direction(graph, from, at).x()));
  double used_tangent = 0.0;
  while (route.path.length() + edgeLength(graph, from, at) - used_tangent < min_length) {
    const std::vector<Candidate> options = candidates(graph, limits, params, from, at, used_tangent);
    const int chosen = pick(options, rng, logger, at);
    if (chosen < 0) {
      route.dead_end = true;
      logger.warn("route from node {} ends at node {} after {:.0f} m: no way on", start_node, at,
                  route.path.length() + edgeLength(graph, from, at) - used_tangent);
      break;
    }
    const Candidate& next = options[static_cast<std::size_t>(chosen)];
    route.path.appendLine(edgeLength(graph, from, at) - used_tangent - next.corner.tangent_length);
    maybeStop(route, params, rng, at);
    appendCorner(route.path, next.corner);
    route.nodes.push_back(at);
    used_tangent = next.corner.tangent_length;
    from = at;
    at = next.node;
  }
  route.path.appendLine(edgeLength(graph, from, at) - used_tangent);
  route.nodes.push_back(at);
  return route;
}

std::vector<int> chooseStartNodes(const LaneGraph& graph, int count, std::uint64_t seed,
                                  const std::vector<int>& excluded, double min_separation_m) {
  validateLaneGraph(graph);
  std::vector<int> pool;
  for (int n = 0; n < static_cast<int>(graph.nodes.size()); ++n) {
    const bool is_excluded = std::find(excluded.begin(), excluded.end(), n) != excluded.end();
    if (!is_excluded && !graph.neighbours(n).empty()) pool.push_back(n);
  }
  if (count < 0 || count > static_cast<int>(pool.size())) {
    throw std::invalid_argument(fmt::format(
        "chooseStartNodes: {} start nodes requested, the lane graph has {} free nodes with lanes",
        count, pool.size()));
  }
  std::mt19937_64 rng(seed ^ 0x57a27ULL);
  std::shuffle(pool.begin(), pool.end(), rng);
  std::vector<int> taken = excluded;
  std::vector<int> chosen;
  std::vector<bool> used(pool.size(), false);
  const auto farEnough = [&](int n) {
    return std::all_of(taken.begin(), taken.end(), [&](int t) {
      if (t < 0 || t >= static_cast<int>(graph.nodes.size())) return true;
      return (graph.nodes[static_cast<std::size_t>(n)] - graph.nodes[static_cast<std::size_t>(t)]).norm() >=
             min_separation_m;
    });
  };
  for (int pass = 0; pass < 2 && static_cast<int>(chosen.size()) < count; ++pass) {
    for (std::size_t i = 0; i < pool.size() && static_cast<int>(chosen.size()) < count; ++i) {
      if (used[i] || (pass == 0 && !farEnough(pool[i]))) continue;
      used[i] = true;
      chosen.push_back(pool[i]);
      taken.push_back(pool[i]);
    }
  }
  return chosen;
}

}  // namespace duloc::sim
