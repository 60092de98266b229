// One day of the simulated port: ground, lanes, objects, container slots and crane tracks. The
// same seed gives the same static world on the survey day and on every drive day.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "duloc/sim/lane_graph.hpp"
#include "duloc/sim/terrain.hpp"
#include "duloc/sim/world/world_layout.hpp"
#include "duloc/sim/world/world_objects.hpp"

namespace duloc::sim {

/// One ground position of a yard block that holds a stack of containers or nothing.
struct ContainerSlot {
  std::uint32_t index = 0;  ///< position in World::slots
  int block = 0;
  int row = 0;                                       ///< across the block
  int bay = 0;                                       ///< along the block
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< [m]
  double yaw = 0.0;                                  ///< [rad] of the slot's long axis
  std::uint32_t object_id = 0;                       ///< the stack standing in it, 0 when empty
  ContainerType container = ContainerType::k40ft;
  int tiers = 0;  ///< containers in the stack, 0 when empty
};

/// The footprint of a yard block (containers, its gantry crane and truck lane), axis-aligned.
struct ContainerBlock {
  int index = 0;
  Eigen::AlignedBox2d footprint;  ///< [m]
  std::uint32_t gantry_crane_id = 0;
};

/// A crane's rail: it stands at `position` metres from `start` towards `end`.
struct CraneTrack {
  std::uint32_t object_id = 0;
  ObjectKind kind = ObjectKind::kGantryCrane;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< [m]
  Eigen::Vector2d end = Eigen::Vector2d::Zero();    ///< [m]
  double position = 0.0;                            ///< [m] along the rail
  int block = -1;                                   ///< gantry cranes: their block

  double length() const { return (end - start).norm(); }
  double yaw() const;
  Eigen::Vector2d pointAt(double s) const;
};

/// A crane rail standing proud of the concrete, as the wheels and the LiDAR meet it.
struct RailLine {
  std::uint32_t object_id = 0;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< [m]
  Eigen::Vector2d end = Eigen::Vector2d::Zero();    ///< [m]
  double width = 0.0;                               ///< [m]
  double height = 0.0;                              ///< above the ground [m]
};

/// A ship moored along the quay edge (y = 0), its hull seaward of it: hull, deck load, deckhouse.
struct Ship {
  std::uint32_t object_id = 0;
  double x_start = 0.0;           ///< bow or stern end along the quay [m]
  double length = 0.0;            ///< [m]
  double beam = 0.0;              ///< [m]
  double hull_top = 0.0;          ///< deck above the quay's ground [m]
  double deck_load = 0.0;         ///< containers on deck, height above the deck [m]
  double house_height = 0.0;      ///< deckhouse above the deck [m]
  bool house_at_start = false;    ///< deckhouse near x_start (else near the other end)
  Eigen::AlignedBox2d footprint;  ///< [m]
};

/// A stretch of the quay where one ship can moor; empty when ship.object_id is 0.
struct Berth {
  double x_start = 0.0;  ///< [m]
  double x_end = 0.0;    ///< [m]
  Ship ship;
};

/// An area left open on purpose (a yard block without containers or crane: an empty apron).
struct OpenArea {
  int block = -1;
  Eigen::AlignedBox2d footprint;  ///< [m]
};

struct World {
  /// An empty world (only the ground object): generateWorld fills it; tests build their own.
  World(WorldPreset preset, std::uint64_t seed, const WorldLayout& layout,
        const Eigen::AlignedBox2d& bounds, const TerrainParams& terrain_params,
        std::uint64_t terrain_seed);

  WorldPreset preset;
  std::uint64_t seed;
  WorldLayout layout;
  Eigen::AlignedBox2d bounds;  ///< [m] in `map`
  TerrainParams terrain_params;
  std::uint64_t terrain_seed;
  Terrain terrain;
  LaneGraph lanes;
  std::vector<WorldObject> objects;  ///< sorted by id; objects[0] is the ground
  std::vector<ContainerSlot> slots;
  std::vector<ContainerBlock> blocks;
  std::vector<CraneTrack> cranes;
  std::vector<RailLine> rails;       ///< quay crane rails (the lanes cross the landside one)
  std::vector<Berth> berths;         ///< empty unless the world has ships (PortFeatures::ships)
  std::vector<OpenArea> open_areas;  ///< empty unless PortFeatures::open_areas
  std::uint32_t next_object_id = 1;

  std::uint32_t groundId() const { return objects.front().id; }
  /// nullptr when no object has that id.
  const WorldObject* find(std::uint32_t id) const;
  WorldObject* find(std::uint32_t id);
  /// Appends an object with a fresh id (is_static from its kind) and returns the id.
  std::uint32_t addObject(ObjectKind kind, std::vector<Shape> shapes);
  /// Removes an object; throws std::invalid_argument if the id is unknown or the ground.
  void removeObject(std::uint32_t id);
};

}  // namespace duloc::sim
