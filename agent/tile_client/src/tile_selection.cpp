// Radius and look-ahead tile selection (see tile_selection.hpp).
#include "duloc/tile_client/tile_selection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace duloc::tile_client {

void validate(const SelectionParams& params) {
  const auto check = [](double value, const char* field) {
    if (!std::isfinite(value) || value < 0.0) {
      throw std::invalid_argument(std::string("tile selection: ") + field +
                                  " must be finite and >= 0");
    }
  };
  check(params.radius_m, "radius_m");
  check(params.prefetch_horizon_s, "prefetch_horizon_s");
  check(params.prefetch_radius_m, "prefetch_radius_m");
}

Selection selectTiles(const map_tiles::TileCatalog& catalog, double x_map, double y_map,
                      double vx_map, double vy_map, const SelectionParams& params) {
  Selection selection;
  selection.near = catalog.namesWithin(x_map, y_map, params.radius_m);
  if (params.prefetch_horizon_s <= 0.0 || !std::isfinite(vx_map) || !std::isfinite(vy_map)) {
    return selection;
  }
  const double ax = x_map + vx_map * params.prefetch_horizon_s;
  const double ay = y_map + vy_map * params.prefetch_horizon_s;
  for (auto& name : catalog.namesWithin(ax, ay, params.prefetch_radius_m)) {
    if (std::find(selection.near.begin(), selection.near.end(), name) == selection.near.end()) {
      selection.prefetch.push_back(std::move(name));
    }
  }
  return selection;
}

}  // namespace duloc::tile_client
