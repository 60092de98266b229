// The mapped coverage: the union of the manifest's tile rectangles as polygons with holes
// (computed with CGAL's boolean set operations; CGAL stays inside coverage_area.cpp), and the
// signed distance of a point to its boundary.
#pragma once

#include <memory>
#include <vector>

#include "duloc/monitor/reports.hpp"

namespace duloc::monitor {

/// A closed ring of (x, y) vertices [m] in `map`, counter-clockwise for outer boundaries.
using Ring = std::vector<std::array<double, 2>>;

struct CoveragePolygon {
  Ring outer;
  std::vector<Ring> holes;
};

class CoverageArea {
 public:
  CoverageArea();  ///< empty: every point is outside
  explicit CoverageArea(const std::vector<MapTile>& tiles);
  ~CoverageArea();
  CoverageArea(CoverageArea&&) noexcept;
  CoverageArea& operator=(CoverageArea&&) noexcept;

  bool empty() const;
  bool contains(double x_m, double y_m) const;
  /// [m] distance to the nearest boundary: positive outside, negative inside; +inf when empty.
  double signedDistance(double x_m, double y_m) const;
  /// [m^2]
  double area() const;
  const std::vector<CoveragePolygon>& polygons() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duloc::monitor
