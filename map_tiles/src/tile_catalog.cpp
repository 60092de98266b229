// Lookup and proximity queries of the in-memory manifest.
#include "duloc/map_tiles/tile_catalog.hpp"

#include <algorithm>
#include <utility>

namespace duloc::map_tiles {

const TileCatalogEntry* TileCatalog::find(const std::string& name) const {
  const auto it = std::lower_bound(
      tiles.begin(), tiles.end(), name,
      [](const TileCatalogEntry& entry, const std::string& key) { return entry.name < key; });
  if (it == tiles.end() || it->name != name) return nullptr;
  return &*it;
}

double squaredDistanceToCell(const TileCatalogEntry& entry, double x_map, double y_map) {
  const double dx = std::max({entry.min_x_m - x_map, 0.0, x_map - entry.max_x_m});
  const double dy = std::max({entry.min_y_m - y_map, 0.0, y_map - entry.max_y_m});
  return dx * dx + dy * dy;
}

std::vector<std::string> TileCatalog::namesWithin(double x_map, double y_map,
                                                  double radius_m) const {
  std::vector<std::pair<double, const TileCatalogEntry*>> near;
  const double r2 = radius_m * radius_m;
  for (const auto& entry : tiles) {
    const double d2 = squaredDistanceToCell(entry, x_map, y_map);
    if (d2 <= r2) near.emplace_back(d2, &entry);
  }
  std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second->name < b.second->name;
  });
  std::vector<std::string> names;
  names.reserve(near.size());
  for (const auto& [d2, entry] : near) names.push_back(entry->name);
  return names;
}

void sortEntries(TileCatalog& catalog) {
  std::sort(catalog.tiles.begin(), catalog.tiles.end(),
            [](const TileCatalogEntry& a, const TileCatalogEntry& b) { return a.name < b.name; });
}

}  // namespace duloc::map_tiles
