// Hand-made scenes for the motion tests: a grid of lanes and flat or undulating ground, so the
// tests do not depend on the world generator.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>

#include "duloc/sim/lane_graph.hpp"
#include "duloc/sim/terrain.hpp"

namespace duloc::sim::testing {

/// cols x rows nodes spaced `spacing` metres apart, joined to their four neighbours.
inline LaneGraph gridGraph(int cols, int rows, double spacing, double lane_width = 8.0) {
  LaneGraph graph;
  graph.lane_width = lane_width;
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) graph.nodes.emplace_back(i * spacing, j * spacing);
  }
  const auto id = [cols](int i, int j) { return j * cols + i; };
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      if (i + 1 < cols) graph.edges.emplace_back(id(i, j), id(i + 1, j));
      if (j + 1 < rows) graph.edges.emplace_back(id(i, j), id(i, j + 1));
    }
  }
  return graph;
}

/// Lane rows at y = 0, 14, 34 and 80 m, three columns 120 m apart: like the port's quay lane with
/// short connectors, where a 90 degree corner with the preferred transitions (~16 m of tangent)
/// does not fit.
inline LaneGraph ladderGraph() {
  LaneGraph graph;
  const double rows[] = {0.0, 14.0, 34.0, 80.0};
  for (double y : rows) {
    for (int i = 0; i < 3; ++i) graph.nodes.emplace_back(120.0 * i, y);
  }
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 3; ++i) {
      if (i + 1 < 3) graph.edges.emplace_back(3 * j + i, 3 * j + i + 1);
      if (j + 1 < 4) graph.edges.emplace_back(3 * j + i, 3 * (j + 1) + i);
    }
  }
  return graph;
}

inline Terrain flatTerrain() {
  TerrainParams params;
  params.grade_x = 0.0;
  params.grade_y = 0.0;
  params.undulation_amplitude = 0.0;
  return Terrain(params, 1);
}

/// The default port ground: grade and undulations of a few centimetres.
inline Terrain portTerrain(std::uint64_t seed = 7) { return Terrain(TerrainParams{}, seed); }

inline double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// Distance from p to the nearest lane centre line.
inline double distanceToLanes(const LaneGraph& graph, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : graph.edges) {
    best = std::min(best, distanceToSegment(p, graph.nodes[static_cast<std::size_t>(a)],
                                            graph.nodes[static_cast<std::size_t>(b)]));
  }
  return best;
}

}  // namespace duloc::sim::testing
