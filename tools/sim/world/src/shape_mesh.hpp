// Triangle meshes of shapes and of the terrain, as Embree's triangle geometry takes them.
#pragma once

#include <cstdint>
#include <vector>

#include "duloc/sim/terrain.hpp"
#include "duloc/sim/world/world_objects.hpp"

namespace duloc::sim::detail {

struct TriangleMesh {
  std::vector<float> vertices;         ///< x y z per vertex
  std::vector<std::uint32_t> indices;  ///< three per triangle, counter-clockwise seen from outside

  std::size_t vertexCount() const { return vertices.size() / 3; }
  std::size_t triangleCount() const { return indices.size() / 3; }
};

/// Appends the closed surface of `shape` (12 triangles for a box, a 12-sided prism for a
/// cylinder) and returns how many triangles it added.
std::size_t appendShape(const Shape& shape, TriangleMesh& mesh);

/// The terrain sampled on a grid of `cell` metres covering [min, max] (cells shrink to fit).
TriangleMesh terrainMesh(const Terrain& terrain, const Eigen::Vector2d& min,
                         const Eigen::Vector2d& max, double cell);

}  // namespace duloc::sim::detail
