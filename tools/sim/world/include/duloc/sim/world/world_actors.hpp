// The world's own moving machines during a drive: gantry cranes travelling slowly along their
// block and the containers they hoist up and down under them. Poses are pure functions of time
// (deterministic from a seed), so the scenario can update the scene per sweep.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <vector>

#include "duloc/sim/world/port_scene.hpp"
#include "duloc/sim/world/world.hpp"

namespace duloc::sim {

struct ActorParams {
  double moving_crane_share = 0.5;  ///< share of the gantry cranes that work during the drive, 0..1
  double travel_time_s = 60.0;      ///< one move along the block [s]
  double hoist_time_s = 40.0;       ///< container down and up again while the crane stands [s]
  double travel_window = 25.0;      ///< targets within +- this of the crane's day position [m]
  double hoist_low = 1.5;           ///< container bottom at its lowest, on a truck chassis [m]
  double hoist_high = 15.0;         ///< container bottom when carried, above 5-high stacks [m]
};

/// A moving world object: its shapes in its own frame and its pose over time.
struct WorldActor {
  std::uint32_t object_id = 0;
  ObjectKind kind = ObjectKind::kGantryCrane;
  std::vector<Shape> shapes_in_object;
  std::function<Eigen::Isometry3d(double t_s)> T_map_object_at;
};

struct WorldActors {
  std::vector<WorldActor> actors;
  /// World objects the actors replace: leave them out of the PortScene's static part.
  std::vector<std::uint32_t> replaced_static_ids;
  /// First id used by no world object and no actor (the scenario numbers traffic from here).
  std::uint32_t next_free_id = 0;
};

/// Picks round(share x gantry cranes) cranes (each with a hoisted container, whose id is new).
/// Throws std::invalid_argument if a parameter is out of range.
WorldActors makeWorldActors(const World& world, const ActorParams& params, std::uint64_t seed);

/// An instance and the function that poses it (world actors, traffic IGVs, trucks).
struct AnimatedInstance {
  InstanceId instance = 0;
  std::function<Eigen::Isometry3d(double t_s)> T_map_object_at;
};

/// Registers one prototype per actor and creates its instance at t_s = 0. The scene must have
/// been built without `actors.replaced_static_ids`.
std::vector<AnimatedInstance> addActorsToScene(PortScene& scene, const WorldActors& actors);

/// Poses every instance at `t_s`; the caller commits the scene afterwards.
void updateAnimatedInstances(PortScene& scene, const std::vector<AnimatedInstance>& animated,
                             double t_s);

}  // namespace duloc::sim
