// Per-voxel local planes. The plane itself comes from CGAL's linear_least_squares_fitting_3
// (principal component analysis of the voxel's points, diagonalised with Eigen): it is the
// reviewed, documented PCA fit, centring the covariance on the centroid before the eigen-solve
// and defined for degenerate input (coincident or collinear points), which a hand-rolled solve
// would have to get right again. CGAL stays in this one file because its headers are heavy.
// Thickness and planarity are then measured against the fitted plane: the residual rms
// distance is the smallest eigenvalue's square root, the in-plane spread gives the other two.
#include "duloc/map_tiles/plane_fit.hpp"

#include <CGAL/Eigen_diagonalize_traits.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/linear_least_squares_fitting_3.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "duloc/map_tiles/tile_error.hpp"

namespace duloc::map_tiles {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point3 = Kernel::Point_3;
using Plane3 = Kernel::Plane_3;
using Vector3 = Kernel::Vector_3;

Vector3 unit(const Vector3& v) { return v / std::sqrt(v.squared_length()); }

// Normals have no sign for point-to-plane matching; fixing one keeps tiles reproducible.
Vector3 oriented(const Vector3& n) {
  const bool flip = n.z() < 0.0 || (n.z() == 0.0 && (n.x() < 0.0 || (n.x() == 0.0 && n.y() < 0.0)));
  return flip ? -n : n;
}

// Eigenvalues of the in-plane 2x2 covariance [a b; b c], larger first.
std::pair<double, double> eigen2(double a, double b, double c) {
  const double mean = 0.5 * (a + c);
  const double radius = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  return {mean + radius, std::max(mean - radius, 0.0)};
}

}  // namespace

void validate(const PlaneFitParams& params) {
  if (!(params.voxel_size_m > 0.0) || !std::isfinite(params.voxel_size_m)) {
    throw TileError(TileErrorKind::kInvalidArgument,
                    fmt::format("plane fit: voxel_size_m = {} must be > 0", params.voxel_size_m));
  }
  if (params.min_points < 3) {
    throw TileError(TileErrorKind::kInvalidArgument,
                    fmt::format("plane fit: min_points = {} must be >= 3", params.min_points));
  }
  if (!(params.min_planarity >= 0.0 && params.min_planarity <= 1.0)) {
    throw TileError(
        TileErrorKind::kInvalidArgument,
        fmt::format("plane fit: min_planarity = {} must be in [0, 1]", params.min_planarity));
  }
}

bool fitPlane(const std::vector<TilePoint>& points, VoxelPlane& plane) {
  if (points.size() < 3) return false;
  std::vector<Point3> cgal_points;
  cgal_points.reserve(points.size());
  for (const TilePoint& p : points) cgal_points.emplace_back(p.x, p.y, p.z);
  Plane3 fitted;
  Point3 centroid;
  CGAL::linear_least_squares_fitting_3(cgal_points.begin(), cgal_points.end(), fitted, centroid,
                                       CGAL::Dimension_tag<0>(), Kernel(),
                                       CGAL::Eigen_diagonalize_traits<double, 3>());
  const Vector3 normal = unit(fitted.orthogonal_vector());
  const Vector3 u = unit(fitted.base1());
  const Vector3 v = unit(fitted.base2());
  double suu = 0.0, suv = 0.0, svv = 0.0, snn = 0.0;
  for (const Point3& p : cgal_points) {
    const Vector3 d = p - centroid;
    const double du = d * u, dv = d * v, dn = d * normal;
    suu += du * du;
    suv += du * dv;
    svv += dv * dv;
    snn += dn * dn;
  }
  const double n = static_cast<double>(cgal_points.size());
  const auto [l1, l2] = eigen2(suu / n, suv / n, svv / n);
  const double l3 = snn / n;
  if (!(l1 > 0.0) || !std::isfinite(normal.squared_length())) return false;
  const Vector3 out = oriented(normal);
  plane.centroid[0] = static_cast<float>(centroid.x());
  plane.centroid[1] = static_cast<float>(centroid.y());
  plane.centroid[2] = static_cast<float>(centroid.z());
  plane.normal[0] = static_cast<float>(out.x());
  plane.normal[1] = static_cast<float>(out.y());
  plane.normal[2] = static_cast<float>(out.z());
  plane.thickness_m = static_cast<float>(std::sqrt(l3));
  plane.planarity = static_cast<float>(std::clamp((l2 - l3) / std::max({l1, l2, l3}), 0.0, 1.0));
  plane.point_count = static_cast<std::uint32_t>(points.size());
  return true;
}

std::vector<VoxelPlane> fitVoxelPlanes(const std::vector<TilePoint>& points,
                                       const PlaneFitParams& params) {
  validate(params);
  std::vector<std::pair<VoxelKey, std::size_t>> keyed(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    keyed[i] = {voxelKeyOf(points[i], params.voxel_size_m), i};
  }
  const auto before = [](const auto& a, const auto& b) {
    return a.first == b.first ? a.second < b.second : a.first < b.first;
  };
  // A tile's points come in canonical (voxel) order already: then the sort is a scan.
  if (!std::is_sorted(keyed.begin(), keyed.end(), before)) {
    std::sort(keyed.begin(), keyed.end(), before);
  }
  std::vector<VoxelPlane> planes;
  std::vector<TilePoint> voxel_points;
  for (std::size_t begin = 0; begin < keyed.size();) {
    std::size_t end = begin;
    while (end < keyed.size() && keyed[end].first == keyed[begin].first) ++end;
    if (end - begin >= params.min_points) {
      voxel_points.clear();
      for (std::size_t i = begin; i < end; ++i) voxel_points.push_back(points[keyed[i].second]);
      VoxelPlane plane;
      plane.key = keyed[begin].first;
      if (fitPlane(voxel_points, plane) && plane.planarity >= params.min_planarity) {
        planes.push_back(plane);
      }
    }
    begin = end;
  }
  return planes;
}

}  // namespace duloc::map_tiles
