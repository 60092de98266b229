// The drivable lanes of the port: an undirected graph of straight lane segments in the `map`
// frame (x, y only; z comes from the terrain). Vehicles and traffic plan their routes on it.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace duloc::sim {

struct LaneGraph {
  std::vector<Eigen::Vector2d> nodes;      ///< intersections and lane ends [m]
  std::vector<std::pair<int, int>> edges;  ///< straight lanes between two nodes
  double lane_width = 8.0;                 ///< [m], free width around each edge

  /// Indices of the nodes joined to `node` by an edge.
  std::vector<int> neighbours(int node) const {
    std::vector<int> result;
    for (const auto& [a, b] : edges) {
      if (a == node) result.push_back(b);
      if (b == node) result.push_back(a);
    }
    return result;
  }
};

}  // namespace duloc::sim
