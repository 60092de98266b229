// How far a point is, horizontally, from the nearest container stack or crane: what shades and
// reflects a GNSS antenna in a port. Looked up in a grid, capped at a range.
#pragma once

#include <Eigen/Core>
#include <unordered_map>
#include <vector>

#include "duloc/sim/world/world.hpp"

namespace duloc::sim {

class StructureProximity {
 public:
  /// Indexes the stacks and cranes of `world` (their shapes' footprints).
  StructureProximity(const World& world, double range_m = 10.0);
  /// Horizontal distance from p_map to the nearest structure footprint, at most range_m [m].
  double distance(const Eigen::Vector2d& p_map) const;

 private:
  struct Footprint {
    Eigen::Vector2d centre;
    Eigen::Vector2d half_size;  ///< boxes: half length and width; cylinders: radius, 0
    double yaw = 0.0;
    bool round = false;
  };
  long long cellKey(long long ix, long long iy) const { return ix * 1'000'003LL + iy; }

  double range_m_;
  std::vector<Footprint> footprints_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

}  // namespace duloc::sim
