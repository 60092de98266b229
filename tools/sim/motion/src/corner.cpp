// Corner geometry: sizes the transitions, then measures tangent length and lane offset on a
// copy of the curve laid out from the origin with heading 0.
#include "duloc/sim/motion/corner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace duloc::sim {
namespace {

constexpr double kStraightAngle = 1e-6;  // [rad]
constexpr int kOffsetSamples = 64;

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double span = ab.squaredNorm();
  const double t = span > 0.0 ? std::clamp((p - a).dot(ab) / span, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

CornerShape designCorner(double turn_angle, double radius, double curvature_rate) {
  if (!(std::abs(turn_angle) < M_PI) || !(radius > 0.0) || !(curvature_rate > 0.0)) {
    throw std::invalid_argument(fmt::format(
        "designCorner: need |turn_angle| < pi, radius > 0, curvature_rate > 0; got {}, {}, {}",
        turn_angle, radius, curvature_rate));
  }
  CornerShape corner;
  corner.turn_angle = turn_angle;
  const double turn = std::abs(turn_angle);
  if (turn < kStraightAngle) return corner;
  const double sign = turn_angle > 0.0 ? 1.0 : -1.0;
  const double max_curvature = 1.0 / radius;
  // Two full transitions turn max_curvature^2 / curvature_rate; gentler turns skip the arc.
  const double full_transition_turn = max_curvature * max_curvature / curvature_rate;
  double peak = max_curvature;
  if (turn < full_transition_turn) peak = std::sqrt(curvature_rate * turn);
  corner.sharpness = curvature_rate;
  corner.peak_curvature = sign * peak;
  corner.clothoid_length = peak / curvature_rate;
  corner.arc_length = std::max(0.0, (turn - peak * corner.clothoid_length) / peak);

  Path local(Eigen::Vector2d::Zero(), 0.0);
  appendCorner(local, corner);
  const Eigen::Vector2d end = local.end().position;
  // Intersection of the incoming line (y = 0) with the outgoing line through `end`.
  const double back = end.y() / std::sin(turn_angle);
  corner.tangent_length = end.x() - back * std::cos(turn_angle);
  const Eigen::Vector2d node(corner.tangent_length, 0.0);
  double offset = 0.0;
  for (int i = 0; i <= kOffsetSamples; ++i) {
    const Eigen::Vector2d p = local.at(local.length() * i / kOffsetSamples).position;
    offset = std::max(offset, std::min(distanceToSegment(p, Eigen::Vector2d::Zero(), node),
                                       distanceToSegment(p, node, end)));
  }
  corner.lane_offset = offset;
  return corner;
}

void appendCorner(Path& path, const CornerShape& corner) {
  if (corner.straight()) return;
  const double sign = corner.peak_curvature > 0.0 ? 1.0 : -1.0;
  path.appendClothoid(corner.clothoid_length, 0.0, sign * corner.sharpness);
  path.appendArc(corner.arc_length, corner.peak_curvature);
  path.appendClothoid(corner.clothoid_length, corner.peak_curvature, -sign * corner.sharpness);
}

}  // namespace duloc::sim
