// Box, prism and height-field triangulation.
#include "shape_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace duloc::sim::detail {
namespace {

constexpr int kCylinderSides = 12;

std::uint32_t addVertex(TriangleMesh& mesh, const Eigen::Vector3d& p) {
  const auto index = static_cast<std::uint32_t>(mesh.vertexCount());
  mesh.vertices.push_back(static_cast<float>(p.x()));
  mesh.vertices.push_back(static_cast<float>(p.y()));
  mesh.vertices.push_back(static_cast<float>(p.z()));
  return index;
}

void addTriangle(TriangleMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

/// A prism from a counter-clockwise polygon (seen from above) between two heights.
std::size_t appendPrism(const std::vector<Eigen::Vector2d>& polygon, double bottom, double top,
                        TriangleMesh& mesh) {
  const auto n = static_cast<std::uint32_t>(polygon.size());
  const auto first = static_cast<std::uint32_t>(mesh.vertexCount());
  for (const Eigen::Vector2d& p : polygon) addVertex(mesh, Eigen::Vector3d(p.x(), p.y(), bottom));
  for (const Eigen::Vector2d& p : polygon) addVertex(mesh, Eigen::Vector3d(p.x(), p.y(), top));
  const std::size_t before = mesh.triangleCount();
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    addTriangle(mesh, first + i, first + j, first + n + j);
    addTriangle(mesh, first + i, first + n + j, first + n + i);
  }
  for (std::uint32_t i = 1; i + 1 < n; ++i) {
    addTriangle(mesh, first + n, first + n + i, first + n + i + 1);  // top, facing up
    addTriangle(mesh, first, first + i + 1, first + i);              // bottom, facing down
  }
  return mesh.triangleCount() - before;
}

}  // namespace

std::size_t appendShape(const Shape& shape, TriangleMesh& mesh) {
  if (!(shape.size.array() > 0.0).all() || !shape.centre.allFinite()) {
    throw std::invalid_argument("shape mesh: a shape needs a finite centre and a positive size");
  }
  const Eigen::Vector2d c = shape.centre.head<2>();
  std::vector<Eigen::Vector2d> polygon;
  if (shape.type == ShapeType::kBox) {
    const Eigen::Rotation2Dd rotation(shape.yaw);
    const Eigen::Vector2d half = 0.5 * shape.size.head<2>();
    for (const auto& [sx, sy] :
         std::array<std::pair<double, double>, 4>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}) {
      polygon.push_back(c + rotation * Eigen::Vector2d(sx * half.x(), sy * half.y()));
    }
  } else {
    const double radius = 0.5 * shape.size.x();
    for (int i = 0; i < kCylinderSides; ++i) {
      const double angle = 2.0 * M_PI * i / kCylinderSides;
      polygon.push_back(c + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
  }
  const double half_height = 0.5 * shape.size.z();
  return appendPrism(polygon, shape.centre.z() - half_height, shape.centre.z() + half_height, mesh);
}

TriangleMesh terrainMesh(const Terrain& terrain, const Eigen::Vector2d& min,
                         const Eigen::Vector2d& max, double cell) {
  if (!(cell > 0.0) || !(max.array() > min.array()).all()) {
    throw std::invalid_argument("terrain mesh: needs a positive cell and non-empty bounds");
  }
  const int nx = std::max(1, static_cast<int>(std::ceil((max.x() - min.x()) / cell)));
  const int ny = std::max(1, static_cast<int>(std::ceil((max.y() - min.y()) / cell)));
  const double dx = (max.x() - min.x()) / nx;
  const double dy = (max.y() - min.y()) / ny;
  TriangleMesh mesh;
  mesh.vertices.reserve(static_cast<std::size_t>((nx + 1) * (ny + 1) * 3));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = min.x() + i * dx;
      const double y = min.y() + j * dy;
      addVertex(mesh, Eigen::Vector3d(x, y, terrain.height(x, y)));
    }
  }
  mesh.indices.reserve(static_cast<std::size_t>(nx * ny * 6));
  const auto row = static_cast<std::uint32_t>(nx + 1);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const auto v = static_cast<std::uint32_t>(j) * row + static_cast<std::uint32_t>(i);
      addTriangle(mesh, v, v + 1, v + row + 1);
      addTriangle(mesh, v, v + row + 1, v + row);
    }
  }
  return mesh;
}

}  // namespace duloc::sim::detail
