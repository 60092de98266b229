// Closest surface of the world: signed-distance functions of boxes and cylinders, the terrain's
// height over its normal.
#include "duloc/sim/mapscore/surface_distance.hpp"

#include <algorithm>
#include <cmath>

namespace duloc::sim {
namespace {

/// Signed distance of a 2-D or 3-D "box" with per-axis excess q = |p| - half: outside the
/// length of the positive part, inside the largest (negative) component.
template <typename Vector>
double boxSdf(const Vector& q) {
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

}  // namespace

double shapeSurfaceDistance(const Shape& shape, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - shape.centre;
  if (shape.type == ShapeType::kCylinder) {
    const Eigen::Vector2d q(d.head<2>().norm() - 0.5 * shape.size.x(),
                            std::abs(d.z()) - 0.5 * shape.size.z());
    return std::abs(boxSdf(q));
  }
  const double c = std::cos(shape.yaw);
  const double s = std::sin(shape.yaw);
  const Eigen::Vector3d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
  return std::abs(boxSdf(Eigen::Vector3d(local.cwiseAbs() - 0.5 * shape.size)));
}

SurfaceDistance::SurfaceDistance(const World& world, double search_m)
    : terrain_(world.terrain), search_m_(search_m) {
  for (const WorldObject& object : world.objects) {
    for (const Shape& shape : object.shapes) {
      const double reach = 0.5 * shape.size.head<2>().norm() + search_m_;
      const Eigen::Array2d lo = (shape.centre.head<2>().array() - reach) / search_m_;
      const Eigen::Array2d hi = (shape.centre.head<2>().array() + reach) / search_m_;
      for (auto ix = static_cast<long long>(std::floor(lo.x()));
           ix <= static_cast<long long>(std::floor(hi.x())); ++ix) {
        for (auto iy = static_cast<long long>(std::floor(lo.y()));
             iy <= static_cast<long long>(std::floor(hi.y())); ++iy) {
          cells_[cellKey(ix, iy)].push_back(shapes_.size());
        }
      }
      shapes_.push_back(shape);
    }
  }
}

double SurfaceDistance::distance(const Eigen::Vector3d& p_map) const {
  // The ground z = h(x, y): vertical gap projected on the normal (exact for a plane).
  const Eigen::Vector2d gradient = terrain_.gradient(p_map.x(), p_map.y());
  double best = std::abs(p_map.z() - terrain_.height(p_map.x(), p_map.y())) /
                std::sqrt(1.0 + gradient.squaredNorm());
  const auto ix = static_cast<long long>(std::floor(p_map.x() / search_m_));
  const auto iy = static_cast<long long>(std::floor(p_map.y() / search_m_));
  const auto cell = cells_.find(cellKey(ix, iy));
  if (cell == cells_.end()) return best;
  for (std::size_t index : cell->second)
    best = std::min(best, shapeSurfaceDistance(shapes_[index], p_map));
  return best;
}

}  // namespace duloc::sim
