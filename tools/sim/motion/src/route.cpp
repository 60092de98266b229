// Route planning: a random walk over the lane graph that only takes corners which fit and keep
// the drive going (see TurnOptions), turned into a path of lines and rounded corners.
#include "duloc/sim/motion/route.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <utility>

#include "duloc/sim/motion/corner.hpp"
#include "turn_options.hpp"

namespace duloc::sim {
namespace {

using LaneVisits = std::map<std::pair<int, int>, int>;  // undirected lane -> times driven

std::pair<int, int> laneKey(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// Keeps the options whose lane was driven least often (a greedy walk that covers the graph).
std::vector<int> leastVisited(const std::vector<int>& pool, const std::vector<TurnOption>& options,
                              const LaneVisits& visits, int at) {
  auto count = [&](int i) {
    const auto it = visits.find(laneKey(at, options[static_cast<std::size_t>(i)].next));
    return it == visits.end() ? 0 : it->second;
  };
  int fewest = -1;
  for (int i : pool) fewest = fewest < 0 ? count(i) : std::min(fewest, count(i));
  std::vector<int> kept;
  for (int i : pool) {
    if (count(i) == fewest) kept.push_back(i);
  }
  return kept;
}

// Uniform among the viable options (the least driven ones when covering); else among those that
// fit and stay in lane; else the fitting one with the smallest lane offset (reported). -1 when
// nothing fits.
int pick(const std::vector<TurnOption>& options, std::mt19937_64& rng, const Logger& logger, int at,
         const LaneVisits* visits) {
  std::vector<int> good;
  std::vector<int> ok;
  int least_offset = -1;
  for (int i = 0; i < static_cast<int>(options.size()); ++i) {
    const TurnOption& o = options[static_cast<std::size_t>(i)];
    if (!o.fits) continue;
    if (o.viable) good.push_back(i);
    if (o.in_lane) ok.push_back(i);
    if (least_offset < 0 ||
        o.corner.lane_offset < options[static_cast<std::size_t>(least_offset)].corner.lane_offset) {
      least_offset = i;
    }
  }
  std::vector<int> pool = !good.empty() ? good : ok;
  if (visits != nullptr && !pool.empty()) pool = leastVisited(pool, options, *visits, at);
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
    const auto& nodes = graph.nodes;
    if ((nodes[static_cast<std::size_t>(a)] - nodes[static_cast<std::size_t>(b)]).norm() < 1e-6) {
      throw std::invalid_argument(
          fmt::format("LaneGraph.edges[{}] = ({}, {}) has zero length", i, a, b));
    }
  }
  if (!(graph.lane_width > 0.0)) {
    throw std::invalid_argument(
        fmt::format("LaneGraph.lane_width must be > 0, got {}", graph.lane_width));
  }
}

Route planRoute(const LaneGraph& graph, const MotionLimits& limits, const RouteParams& params,
                double min_length, std::uint64_t seed, int start_node, const Logger& logger) {
  validateLaneGraph(graph);
  validate(limits);
  validate(params);
  if (start_node < 0 || start_node >= static_cast<int>(graph.nodes.size())) {
    throw std::invalid_argument(
        fmt::format("planRoute: start node {} is not in the lane graph ({} nodes)", start_node,
                    graph.nodes.size()));
  }
  const std::vector<int> first = graph.neighbours(start_node);
  if (first.empty()) {
    throw std::invalid_argument(fmt::format("planRoute: start node {} has no lane", start_node));
  }
  std::mt19937_64 rng(seed ^ 0x5eedf00dULL);
  TurnOptions turns(graph, limits, params);
  // First lane: uniform among those from which the drive can go on.
  std::vector<int> first_viable;
  for (int n : first) {
    for (const TurnOption& o : turns.at(start_node, n, 0.0)) {
      if (o.viable) {
        first_viable.push_back(n);
        break;
      }
    }
  }
  const std::vector<int>& first_pool = first_viable.empty() ? first : first_viable;
  std::uniform_int_distribution<std::size_t> first_index(0, first_pool.size() - 1);
  int from = start_node;
  int at = first_pool[first_index(rng)];
  Route route;
  route.nodes = {start_node};
  route.path = Path(graph.nodes[static_cast<std::size_t>(from)], turns.heading(from, at));
  double used_tangent = 0.0;
  LaneVisits visits;
  ++visits[laneKey(from, at)];
  while (route.path.length() + turns.edgeLength(from, at) - used_tangent < min_length) {
    const std::vector<TurnOption> options = turns.at(from, at, used_tangent);
    const int chosen = pick(options, rng, logger, at, params.cover_lanes ? &visits : nullptr);
    if (chosen < 0) {
      route.dead_end = true;
      logger.warn("route from node {} ends at node {} after {:.0f} m: no way on", start_node, at,
                  route.path.length() + turns.edgeLength(from, at) - used_tangent);
      break;
    }
    const TurnOption& next = options[static_cast<std::size_t>(chosen)];
    route.path.appendLine(turns.edgeLength(from, at) - used_tangent - next.corner.tangent_length);
    maybeStop(route, params, rng, at);
    appendCorner(route.path, next.corner);
    route.nodes.push_back(at);
    used_tangent = next.corner.tangent_length;
    from = at;
    at = next.next;
    ++visits[laneKey(from, at)];
  }
  route.path.appendLine(turns.edgeLength(from, at) - used_tangent);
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
      return (graph.nodes[static_cast<std::size_t>(n)] - graph.nodes[static_cast<std::size_t>(t)])
                 .norm() >= min_separation_m;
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
