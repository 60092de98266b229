// Changed tiles from the simulator's world description.
#include "duloc/replay/changed_tiles.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "duloc/map_tiles/tile_id.hpp"

namespace duloc::replay {
namespace {

struct Footprint {
  double min_x, min_y, max_x, max_y;  ///< [m] axis-aligned, conservative
};

/// A box of size (length, width) centred at (x, y), turned by yaw: its axis-aligned bounds.
Footprint footprint(double x, double y, double length, double width, double yaw) {
  const double c = std::abs(std::cos(yaw));
  const double s = std::abs(std::sin(yaw));
  const double hx = 0.5 * (length * c + width * s);
  const double hy = 0.5 * (length * s + width * c);
  return {x - hx, y - hy, x + hx, y + hy};
}

void addTiles(const Footprint& f, double tile_size_m, std::set<std::string>& tiles) {
  const map_tiles::TileId lo = map_tiles::tileIdAt(f.min_x, f.min_y, tile_size_m);
  const map_tiles::TileId hi = map_tiles::tileIdAt(f.max_x, f.max_y, tile_size_m);
  for (std::int32_t ix = lo.ix; ix <= hi.ix; ++ix) {
    for (std::int32_t iy = lo.iy; iy <= hi.iy; ++iy) tiles.insert(map_tiles::tileName({ix, iy}));
  }
}

const nlohmann::json& need(const nlohmann::json& j, const char* key) {
  if (!j.contains(key))
    throw std::runtime_error(std::string("world description lacks '") + key + "'");
  return j.at(key);
}

}  // namespace

std::map<std::string, int> changedTiles(const nlohmann::json& world, double tile_size_m) {
  const nlohmann::json& changes = need(world, "changes");
  const nlohmann::json& slots = need(world, "slots");
  std::map<std::string, int> counts;
  const auto count = [&counts](const std::set<std::string>& tiles) {
    for (const auto& t : tiles) ++counts[t];
  };
  for (const auto& change : need(changes, "slots")) {
    const auto index = change.at("slot").get<std::size_t>();
    if (index >= slots.size())
      throw std::runtime_error("world description: changed slot out of range");
    const auto& slot = slots.at(index);
    // An empty slot (no container: null) keeps the longer footprint: what left it may have been
    // either.
    const auto& container = slot.at("container");
    const double length =
        container.is_string() && container.get<std::string>() == "20ft" ? 6.06 : 12.19;
    std::set<std::string> tiles;
    addTiles(footprint(slot.at("centre_m")[0].get<double>(), slot.at("centre_m")[1].get<double>(),
                       length, 2.44, slot.at("yaw_rad").get<double>()),
             tile_size_m, tiles);
    count(tiles);
  }
  // Ships that sailed or arrived (worlds with a port's ageing; older files have no "ships"): the
  // hull.
  std::set<std::int64_t> slot_objects;
  for (const auto& ship : changes.value("ships", nlohmann::json::array())) {
    std::set<std::string> tiles;
    const auto& lo = ship.at("min_m");
    const auto& hi = ship.at("max_m");
    addTiles(footprint(0.5 * (lo[0].get<double>() + hi[0].get<double>()),
                       0.5 * (lo[1].get<double>() + hi[1].get<double>()),
                       hi[0].get<double>() - lo[0].get<double>(),
                       hi[1].get<double>() - lo[1].get<double>(), 0.0),
             tile_size_m, tiles);
    count(tiles);
    slot_objects.insert(ship.at("object_id").get<std::int64_t>());
  }
  // Changed objects that are no container slot (cranes moved along their rails): their shapes.
  std::unordered_map<std::int64_t, const nlohmann::json*> objects;
  for (const auto& object : need(world, "objects"))
    objects[object.at("id").get<std::int64_t>()] = &object;
  for (const auto& change : changes.at("slots"))
    slot_objects.insert(change.at("object_id").get<std::int64_t>());
  for (const auto& id : need(changes, "changed_ids")) {
    const auto it = objects.find(id.get<std::int64_t>());
    if (it == objects.end() || slot_objects.count(it->first) > 0) continue;
    std::set<std::string> tiles;
    for (const auto& shape : it->second->value("shapes", nlohmann::json::array())) {
      const auto& c = shape.at("centre_m");
      const auto& size = shape.at("size_m");
      addTiles(footprint(c[0].get<double>(), c[1].get<double>(), size[0].get<double>(),
                         size[1].get<double>(), shape.value("yaw_rad", 0.0)),
               tile_size_m, tiles);
    }
    count(tiles);
  }
  return counts;
}

}  // namespace duloc::replay
