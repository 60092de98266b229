// The local-map plane of one sweep point: a least-squares (PCA) plane through its k nearest map
// points (FAST-LIO's k = 5), kept only if every neighbour lies close to it, so corners, edges and
// clutter give no plane rather than a wrong one.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "duloc/core/point_to_plane.hpp"

namespace duloc::core {

struct PlaneFitParams {
  std::size_t min_points = 5;  ///< fewer neighbours give no plane (at least 3)
  double max_point_distance =
      0.1;                   ///< any neighbour farther than this from the plane rejects it [m]
  double min_spread = 0.01;  ///< std of the points along the plane's narrower in-plane axis:
                             ///< below it the neighbours are (nearly) on a line [m]

  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

struct PlaneFit {
  MapPlane plane;             ///< through the neighbours' centroid; normal of unit length
  double rms = 0.0;           ///< rms distance of the neighbours to the plane [m]
  double max_distance = 0.0;  ///< largest distance of a neighbour to the plane [m]
};

/// The plane through `neighbours` (in `map`), or nothing if there are fewer than min_points, they
/// are collinear, or one lies farther than max_point_distance from the plane. The normal's sign
/// is arbitrary (the point-to-plane residual does not care).
std::optional<PlaneFit> fitPlane(const std::vector<Eigen::Vector3d>& neighbours,
                                 const PlaneFitParams& params = PlaneFitParams{});

}  // namespace duloc::core
