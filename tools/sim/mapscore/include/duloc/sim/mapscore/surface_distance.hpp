// Distance from a point to the nearest true surface of a simulated world: the terrain and every
// object's boxes and upright cylinders, as the LiDAR simulator meshes them (analytic here; the
// terrain mesh's 2 m cells differ from the analytic ground by about a millimetre).
#pragma once

#include <Eigen/Core>
#include <unordered_map>
#include <vector>

#include "duloc/sim/world/world.hpp"

namespace duloc::sim {

class SurfaceDistance {
 public:
  /// Indexes the shapes of `world` in a grid; distances up to `search_m` are exact.
  explicit SurfaceDistance(const World& world, double search_m = 2.0);
  /// Unsigned distance to the nearest surface [m]: exact when at most search_m, else an upper
  /// bound (the ground's, or search_m from a shape).
  double distance(const Eigen::Vector3d& p_map) const;

 private:
  long long cellKey(long long ix, long long iy) const { return ix * 1'000'003LL + iy; }

  const Terrain& terrain_;
  double search_m_;
  std::vector<Shape> shapes_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

/// Unsigned distance from p to the surface of one shape (inside or outside) [m].
double shapeSurfaceDistance(const Shape& shape, const Eigen::Vector3d& p);

}  // namespace duloc::sim
