// A rounded corner at a lane-graph node: clothoid, arc of the minimum turn radius, clothoid,
// symmetric about the corner's bisector, so curvature (and steering) change at a bounded rate.
#pragma once

#include "duloc/sim/motion/path.hpp"

namespace duloc::sim {

struct CornerShape {
  double turn_angle = 0.0;       ///< signed change of heading, left positive [rad]
  double clothoid_length = 0.0;  ///< each of the two transitions [m]
  double arc_length = 0.0;       ///< constant-curvature middle part (0 for gentle turns) [m]
  double peak_curvature = 0.0;   ///< signed [1/m]; |.| <= 1 / radius
  double sharpness = 0.0;        ///< |d(curvature)/ds| of the transitions [1/m^2]
  double tangent_length = 0.0;  ///< from the node back to the curve's start (and on to its end) [m]
  double lane_offset = 0.0;     ///< largest distance of the curve from the two lane lines [m]

  bool straight() const { return clothoid_length == 0.0; }
  double length() const { return 2.0 * clothoid_length + arc_length; }
};

/// Designs the corner for a heading change of turn_angle (|turn_angle| < pi) with arcs of
/// `radius` and transitions of sharpness `curvature_rate`. Turns under a microradian are straight.
CornerShape designCorner(double turn_angle, double radius, double curvature_rate);

/// Appends the corner's three pieces at the end of the path.
void appendCorner(Path& path, const CornerShape& corner);

}  // namespace duloc::sim
