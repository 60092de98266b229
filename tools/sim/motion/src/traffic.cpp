// Traffic planning: kinds, sizes and start nodes, then one body trajectory per actor.
#include "duloc/sim/motion/traffic.hpp"

#include <fmt/format.h>

#include <random>
#include <stdexcept>

#include "duloc/sim/motion/route.hpp"

namespace duloc::sim {

const char* actorKindName(ActorKind kind) { return kind == ActorKind::kTruck ? "truck" : "igv"; }

std::vector<TrafficActor> planTraffic(const LaneGraph& graph, const Terrain& terrain, int count,
                                      double duration_s, std::uint64_t seed,
                                      const TrafficParams& params,
                                      const std::vector<int>& excluded_nodes,
                                      const Logger& logger) {
  if (!(params.truck_fraction >= 0.0 && params.truck_fraction <= 1.0)) {
    throw std::invalid_argument(fmt::format(
        "TrafficParams.truck_fraction must lie in [0, 1], got {}", params.truck_fraction));
  }
  const std::vector<int> starts = chooseStartNodes(graph, count, seed ^ 0x7aff1cULL, excluded_nodes,
                                                   params.min_start_separation_m);
  std::mt19937_64 rng(seed ^ 0x7a11ULL);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<TrafficActor> actors;
  int igvs = 0;
  int trucks = 0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    TrafficActor actor;
    actor.kind = unit(rng) < params.truck_fraction ? ActorKind::kTruck : ActorKind::kIgv;
    const bool truck = actor.kind == ActorKind::kTruck;
    actor.name = fmt::format("{}{:02d}", actorKindName(actor.kind), truck ? ++trucks : ++igvs);
    actor.size = truck ? params.truck_size : params.igv_size;
    actor.start_node = starts[i];
    VehicleBody body;
    body.length = actor.size.x();
    body.width = actor.size.y();
    body.height = actor.size.z();
    body.lidar_height = 0.5 * actor.size.z();  // the box frame sits at mid-height
    const std::uint64_t actor_seed = seed * 0x9e3779b97f4a7c15ULL + i + 1;
    actor.trajectory = planBodyTrajectory(
        graph, terrain, body, truck ? params.truck_limits : params.igv_limits, duration_s,
        actor_seed, actor.start_node, params.route, logger.child(actor.name));
    actors.push_back(std::move(actor));
  }
  logger.debug("planned {} traffic actors ({} IGVs, {} trucks)", actors.size(), igvs, trucks);
  return actors;
}

}  // namespace duloc::sim
