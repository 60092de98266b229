// The prior map's accuracy against the true world: each map point's distance to the nearest true
// surface, summarised. A tool of the simulator, never of the map builder (which cannot see truth).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

#include "duloc/sim/mapscore/surface_distance.hpp"

namespace duloc::sim {

struct MapScore {
  std::size_t points = 0;
  double mean_m = 0.0;
  double p50_m = 0.0;
  double p95_m = 0.0;
  double p99_m = 0.0;
  double within_5cm = 0.0;   ///< share of points within 0.05 m, 0..1
  double within_10cm = 0.0;  ///< share of points within 0.10 m, 0..1

  /// {"points", "mean_m", "p50_m", "p95_m", "p99_m", "within_5cm", "within_10cm"}
  nlohmann::json toJson() const;
};

/// Throws std::invalid_argument for an empty map.
MapScore scoreMap(const std::vector<Eigen::Vector3d>& p_map, const SurfaceDistance& surfaces);

}  // namespace duloc::sim
