// Working gantry cranes: move to a new bay (smooth, slow), stand while the container under the
// trolley goes down to a truck and up again, repeat. Random-access in time: targets come from a
// hash of (seed, cycle), so any t can be evaluated without stepping through earlier cycles.
#include "duloc/sim/world/world_actors.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "seeded_random.hpp"
#include "world_placement.hpp"

namespace duloc::sim {
namespace {

/// Where one working crane goes and when; copied into the pose functions (no references).
struct CraneSchedule {
  CraneTrack track;
  Terrain terrain;
  ActorParams params;
  std::uint64_t seed = 0;
  double home = 0.0;  ///< the crane's position on the day [m]

  double period() const { return params.travel_time_s + params.hoist_time_s; }

  double target(std::int64_t cycle) const {
    detail::Random random(detail::mixSeeds(seed, static_cast<std::uint64_t>(cycle)));
    const double s = home + random.uniform(-params.travel_window, params.travel_window);
    return std::clamp(s, 0.0, track.length());
  }

  /// Track position [m] and hoist height of the container bottom [m] at t_s.
  std::pair<double, double> state(double t_s) const {
    const auto cycle = static_cast<std::int64_t>(std::floor(t_s / period()));
    const double tau = t_s - static_cast<double>(cycle) * period();
    const double from = target(cycle - 1);
    const double to = target(cycle);
    if (tau < params.travel_time_s) {
      const double blend = 0.5 - 0.5 * std::cos(M_PI * tau / params.travel_time_s);
      return {from + (to - from) * blend, params.hoist_high};
    }
    const double u = (tau - params.travel_time_s) / params.hoist_time_s;
    const double lowered = 0.5 - 0.5 * std::cos(2.0 * M_PI * u);
    return {to, params.hoist_high - (params.hoist_high - params.hoist_low) * lowered};
  }

  Eigen::Isometry3d cranePose(double s) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = detail::craneGroundPoint(terrain, track, s);
    T.linear() = Eigen::AngleAxisd(track.yaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return T;
  }
};

void validate(const ActorParams& p) {
  if (!(p.moving_crane_share >= 0.0 && p.moving_crane_share <= 1.0)) {
    throw std::invalid_argument("ActorParams: moving_crane_share must be within [0, 1]");
  }
  if (!(p.travel_time_s > 0.0) || !(p.hoist_time_s > 0.0)) {
    throw std::invalid_argument("ActorParams: travel_time_s and hoist_time_s must be positive");
  }
  if (!(p.travel_window >= 0.0) || !(p.hoist_high > p.hoist_low) || p.hoist_low < 0.0) {
    throw std::invalid_argument(
        "ActorParams: needs travel_window >= 0 and 0 <= hoist_low < hoist_high");
  }
}

}  // namespace

WorldActors makeWorldActors(const World& world, const ActorParams& params, std::uint64_t seed) {
  validate(params);
  std::vector<std::size_t> gantries;
  for (std::size_t i = 0; i < world.cranes.size(); ++i) {
    if (world.cranes[i].kind == ObjectKind::kGantryCrane) gantries.push_back(i);
  }
  detail::Random random(detail::mixSeeds(seed, 0xAC7025ULL));
  for (std::size_t i = gantries.size(); i > 1; --i)
    std::swap(gantries[i - 1], gantries[random.index(i)]);
  const auto working = static_cast<std::size_t>(
      std::llround(params.moving_crane_share * static_cast<double>(gantries.size())));
  gantries.resize(working);
  std::sort(gantries.begin(), gantries.end());

  WorldActors result;
  result.next_free_id = world.next_object_id;
  const GantryCraneSpec spec = detail::gantryCraneSpec(world.layout);
  for (const std::size_t index : gantries) {
    const CraneTrack& track = world.cranes[index];
    const CraneSchedule schedule{track, world.terrain, params,
                                 detail::mixSeeds(seed, track.object_id), track.position};
    result.actors.push_back(
        {track.object_id, ObjectKind::kGantryCrane, gantryCraneShapes(spec),
         [schedule](double t_s) { return schedule.cranePose(schedule.state(t_s).first); }});
    const ContainerType type =
        random.chance(world.layout.share_40ft) ? ContainerType::k40ft : ContainerType::k20ft;
    const double trolley_y = spec.trolley_y;
    result.actors.push_back({result.next_free_id++, ObjectKind::kContainer, containerShapes(type),
                             [schedule, trolley_y](double t_s) {
                               const auto [s, height] = schedule.state(t_s);
                               return schedule.cranePose(s) *
                                      Eigen::Translation3d(0.0, trolley_y, height);
                             }});
    result.replaced_static_ids.push_back(track.object_id);
  }
  return result;
}

std::vector<AnimatedInstance> addActorsToScene(PortScene& scene, const WorldActors& actors) {
  std::vector<AnimatedInstance> animated;
  animated.reserve(actors.actors.size());
  for (const WorldActor& actor : actors.actors) {
    const PrototypeId prototype = scene.registerPrototype(actor.shapes_in_object, actor.kind);
    const InstanceId instance =
        scene.createInstance(prototype, actor.object_id, actor.T_map_object_at(0.0));
    animated.push_back({instance, actor.T_map_object_at});
  }
  return animated;
}

void updateAnimatedInstances(PortScene& scene, const std::vector<AnimatedInstance>& animated,
                             double t_s) {
  for (const AnimatedInstance& item : animated)
    scene.setPose(item.instance, item.T_map_object_at(t_s));
}

}  // namespace duloc::sim
