// world.json writer (nlohmann::ordered_json, so keys keep a fixed, readable order).
#include "duloc/sim/world/world_json.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace duloc::sim {
namespace {

using Json = nlohmann::ordered_json;

/// 0.1 mm is far below anything the map or evaluator resolves, and keeps the file short.
double rounded(double value) { return std::round(value * 1e4) / 1e4; }

Json vec(const Eigen::Vector2d& v) { return Json::array({rounded(v.x()), rounded(v.y())}); }
Json vec(const Eigen::Vector3d& v) {
  return Json::array({rounded(v.x()), rounded(v.y()), rounded(v.z())});
}

Json shapeJson(const Shape& shape) {
  Json j;
  j["type"] = shape.type == ShapeType::kBox ? "box" : "cylinder";
  j["centre_m"] = vec(shape.centre);
  j["size_m"] = vec(shape.size);
  j["yaw_rad"] = rounded(shape.yaw);
  return j;
}

Json objectJson(const WorldObject& object) {
  Json j;
  j["id"] = object.id;
  j["kind"] = kindName(object.kind);
  j["static"] = object.is_static;
  j["changed"] = object.changed;
  Json shapes = Json::array();
  for (const Shape& shape : object.shapes) shapes.push_back(shapeJson(shape));
  j["shapes"] = std::move(shapes);
  return j;
}

Json terrainJson(const World& world) {
  const TerrainParams& p = world.terrain_params;
  return Json{{"seed", world.terrain_seed},
              {"grade_x", p.grade_x},
              {"grade_y", p.grade_y},
              {"undulation_amplitude_m", p.undulation_amplitude},
              {"min_wavelength_m", p.min_wavelength},
              {"max_wavelength_m", p.max_wavelength}};
}

Json lanesJson(const LaneGraph& lanes) {
  Json nodes = Json::array();
  for (const Eigen::Vector2d& node : lanes.nodes) nodes.push_back(vec(node));
  Json edges = Json::array();
  for (const auto& [a, b] : lanes.edges) edges.push_back(Json::array({a, b}));
  return Json{{"lane_width_m", lanes.lane_width},
              {"nodes_m", std::move(nodes)},
              {"edges", std::move(edges)}};
}

Json slotsJson(const World& world) {
  Json slots = Json::array();
  for (const ContainerSlot& slot : world.slots) {
    slots.push_back(
        Json{{"index", slot.index},
             {"block", slot.block},
             {"row", slot.row},
             {"bay", slot.bay},
             {"centre_m", vec(slot.centre)},
             {"yaw_rad", rounded(slot.yaw)},
             {"object_id", slot.object_id},
             {"container", slot.object_id != 0 ? Json(containerTypeName(slot.container)) : Json()},
             {"tiers", slot.tiers}});
  }
  return slots;
}

Json blocksAndCranes(const World& world, Json& cranes) {
  Json blocks = Json::array();
  for (const ContainerBlock& block : world.blocks) {
    blocks.push_back(Json{{"index", block.index},
                          {"min_m", vec(block.footprint.min())},
                          {"max_m", vec(block.footprint.max())},
                          {"gantry_crane_id", block.gantry_crane_id}});
  }
  cranes = Json::array();
  for (const CraneTrack& track : world.cranes) {
    cranes.push_back(Json{{"object_id", track.object_id},
                          {"kind", kindName(track.kind)},
                          {"block", track.block},
                          {"rail_start_m", vec(track.start)},
                          {"rail_end_m", vec(track.end)},
                          {"position_m", rounded(track.position)}});
  }
  return blocks;
}

Json railsJson(const World& world) {
  Json rails = Json::array();
  for (const RailLine& rail : world.rails) {
    rails.push_back(Json{{"object_id", rail.object_id},
                         {"start_m", vec(rail.start)},
                         {"end_m", vec(rail.end)},
                         {"width_m", rail.width},
                         {"height_m", rail.height}});
  }
  return rails;
}

Json box(const Eigen::AlignedBox2d& b) {
  return Json{{"min_m", vec(b.min())}, {"max_m", vec(b.max())}};
}

/// Berths with their ships (null when empty) and the open areas: the port features.
void portFeaturesJson(const World& world, Json& root) {
  Json berths = Json::array();
  for (std::size_t i = 0; i < world.berths.size(); ++i) {
    const Berth& berth = world.berths[i];
    Json ship;
    if (berth.ship.object_id != 0) {
      const Ship& s = berth.ship;
      ship = Json{{"object_id", s.object_id},
                  {"length_m", rounded(s.length)},
                  {"beam_m", rounded(s.beam)},
                  {"hull_top_m", rounded(s.hull_top)},
                  {"deck_load_m", rounded(s.deck_load)},
                  {"house_height_m", rounded(s.house_height)},
                  {"footprint", box(s.footprint)}};
    }
    berths.push_back(Json{{"index", i},
                          {"x_start_m", rounded(berth.x_start)},
                          {"x_end_m", rounded(berth.x_end)},
                          {"ship", std::move(ship)}});
  }
  root["berths"] = std::move(berths);
  Json open = Json::array();
  for (const OpenArea& area : world.open_areas)
    open.push_back(Json{{"block", area.block}, {"footprint", box(area.footprint)}});
  root["open_areas"] = std::move(open);
}

Json shipChangesJson(const DayChanges& changes) {
  Json ships = Json::array();
  for (const ShipChange& change : changes.ship_changes) {
    ships.push_back(Json{{"berth", change.berth},
                         {"change", change.arrived ? "arrived" : "sailed"},
                         {"object_id", change.object_id},
                         {"min_m", vec(change.footprint.min())},
                         {"max_m", vec(change.footprint.max())}});
  }
  return ships;
}

Json changesJson(const DayChanges& changes) {
  Json slots = Json::array();
  for (const SlotChange& change : changes.slot_changes) {
    Json record{{"slot", change.slot},
                {"change", slotChangeName(change.type)},
                {"object_id", change.object_id},
                {"kind", slotChangeKind(change.type)},
                {"tiers_before", change.tiers_before}};
    if (change.type == SlotChangeType::kShifted) record["shift_m"] = vec(change.shift);
    slots.push_back(std::move(record));
  }
  const AgeingMix& mix = changes.mix;
  return Json{{"changed_fraction", changes.changed_fraction},
              {"day_seed", changes.day_seed},
              {"ageing_mix", Json{{"enabled", mix.enabled},
                                  {"tier_share", mix.tier_share},
                                  {"shift_share", mix.shift_share},
                                  {"min_shift_m", mix.min_shift_m},
                                  {"max_shift_m", mix.max_shift_m},
                                  {"max_across_m", mix.max_across_m}}},
              {"changed_slot_count", changes.slot_changes.size()},
              {"slots", std::move(slots)},
              {"ships", shipChangesJson(changes)},
              {"added_ids", changes.added_ids},
              {"removed_ids", changes.removed_ids},
              {"moved_ids", changes.moved_ids},
              {"changed_ids", changes.changed_ids}};
}

}  // namespace

void writeWorldJson(const World& world, const DayChanges* changes, const std::string& path) {
  Json root;
  root["format"] = "duloc-world";
  root["version"] = 1;
  root["frame"] = "map";
  root["preset"] = presetName(world.preset);
  root["seed"] = world.seed;
  root["bounds_m"] = Json{{"min", vec(world.bounds.min())}, {"max", vec(world.bounds.max())}};
  root["terrain"] = terrainJson(world);
  root["lanes"] = lanesJson(world.lanes);
  Json cranes;
  root["blocks"] = blocksAndCranes(world, cranes);
  root["cranes"] = std::move(cranes);
  root["crane_rails"] = railsJson(world);
  portFeaturesJson(world, root);
  root["slots"] = slotsJson(world);
  Json objects = Json::array();
  for (const WorldObject& object : world.objects) objects.push_back(objectJson(object));
  root["objects"] = std::move(objects);
  root["changes"] = changes != nullptr ? changesJson(*changes) : Json();

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("writeWorldJson: cannot open '" + path + "' for writing");
  out << root.dump(1) << '\n';
  out.flush();
  if (!out) throw std::runtime_error("writeWorldJson: writing '" + path + "' failed");
}

}  // namespace duloc::sim
