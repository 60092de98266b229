// Grid of stack and crane footprints for the RTK error model's proximity.
#include "duloc/sim/world/structure_proximity.hpp"

#include <algorithm>
#include <cmath>

namespace duloc::sim {
namespace {

bool isStructure(ObjectKind kind) {
  return kind == ObjectKind::kContainerStack || kind == ObjectKind::kQuayCrane ||
         kind == ObjectKind::kGantryCrane;
}

}  // namespace

StructureProximity::StructureProximity(const World& world, double range_m) : range_m_(range_m) {
  for (const WorldObject& object : world.objects) {
    if (!isStructure(object.kind)) continue;
    for (const Shape& shape : object.shapes) {
      Footprint f;
      f.centre = shape.centre.head<2>();
      f.round = shape.type == ShapeType::kCylinder;
      f.half_size = f.round ? Eigen::Vector2d(0.5 * shape.size.x(), 0.0)
                            : Eigen::Vector2d(0.5 * shape.size.head<2>());
      f.yaw = shape.yaw;
      const double reach = f.half_size.norm() + range_m_;
      const Eigen::Array2d lo = (f.centre.array() - reach) / range_m_;
      const Eigen::Array2d hi = (f.centre.array() + reach) / range_m_;
      for (auto ix = static_cast<long long>(std::floor(lo.x()));
           ix <= static_cast<long long>(std::floor(hi.x())); ++ix) {
        for (auto iy = static_cast<long long>(std::floor(lo.y()));
             iy <= static_cast<long long>(std::floor(hi.y())); ++iy) {
          cells_[cellKey(ix, iy)].push_back(footprints_.size());
        }
      }
      footprints_.push_back(f);
    }
  }
}

double StructureProximity::distance(const Eigen::Vector2d& p_map) const {
  const auto ix = static_cast<long long>(std::floor(p_map.x() / range_m_));
  const auto iy = static_cast<long long>(std::floor(p_map.y() / range_m_));
  const auto cell = cells_.find(cellKey(ix, iy));
  double best = range_m_;
  if (cell == cells_.end()) return best;
  for (std::size_t index : cell->second) {
    const Footprint& f = footprints_[index];
    const Eigen::Vector2d d = p_map - f.centre;
    double gap = 0.0;
    if (f.round) {
      gap = std::max(0.0, d.norm() - f.half_size.x());
    } else {  // the point in the box's own axes, then the distance outside the rectangle
      const double c = std::cos(f.yaw);
      const double s = std::sin(f.yaw);
      const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
      gap = (local.cwiseAbs() - f.half_size).cwiseMax(0.0).norm();
    }
    best = std::min(best, gap);
  }
  return best;
}

}  // namespace duloc::sim
