// Which tiles a vehicle wants loaded: every tile within a radius of it (like Autoware's map
// radius), plus those within the same radius of where it will be a few seconds ahead along its
// velocity, so they are fetched before they are needed.
#pragma once

#include <string>
#include <vector>

#include "duloc/map_tiles/tile_catalog.hpp"

namespace duloc::tile_client {

struct SelectionParams {
  /// [m] tiles whose cell comes this close are kept loaded: the LiDAR's 100 m usable range (the
  /// estimator drops farther returns) plus 10 m, about two seconds of driving
  double radius_m = 110.0;
  double prefetch_horizon_s = 8.0;   ///< [s] look-ahead along the velocity; 0 disables prefetch
  double prefetch_radius_m = 110.0;  ///< [m] radius around the look-ahead point
};

/// Throws std::invalid_argument naming the field when a value is negative or not finite.
void validate(const SelectionParams& params);

struct Selection {
  std::vector<std::string> near;      ///< within radius_m of the vehicle, nearest first
  std::vector<std::string> prefetch;  ///< only near the look-ahead point, nearest to it first
};

/// The tiles of `catalog` a vehicle at (x, y) moving with (vx, vy) [m/s] in `map` wants.
Selection selectTiles(const map_tiles::TileCatalog& catalog, double x_map, double y_map,
                      double vx_map, double vy_map, const SelectionParams& params);

}  // namespace duloc::tile_client
