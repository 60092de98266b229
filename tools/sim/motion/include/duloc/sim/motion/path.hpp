// A planar path in the `map` frame made of clothoid pieces (curvature linear in arc length;
// lines and arcs are the cases of zero sharpness), parameterised by arc length s from its start.
// Pieces are appended at the current end, so position and heading are continuous by construction.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace duloc::sim {

/// The path's geometry at one arc length.
struct PathPoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< [m]
  double heading = 0.0;         ///< [rad], unwrapped: continuous along the whole path
  double curvature = 0.0;       ///< [1/m], positive to the left
  double curvature_rate = 0.0;  ///< d(curvature)/ds [1/m^2]
};

/// One clothoid piece: curvature(u) = curvature0 + sharpness * u for u in [0, length].
struct PathPiece {
  double s_begin = 0.0;  ///< arc length of the piece's start on the path [m]
  double length = 0.0;   ///< [m]
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< [m]
  double heading0 = 0.0;                            ///< [rad]
  double curvature0 = 0.0;                          ///< [1/m]
  double sharpness = 0.0;                           ///< [1/m^2]

  /// Geometry at u metres into the piece (u is clamped to [0, length]).
  PathPoint at(double u) const;
};

class Path {
 public:
  Path() = default;
  Path(const Eigen::Vector2d& start, double heading);

  /// Appends a piece at the current end; throws std::invalid_argument on a negative length.
  void appendClothoid(double length, double curvature0, double sharpness);
  void appendLine(double length) { appendClothoid(length, 0.0, 0.0); }
  void appendArc(double length, double curvature) { appendClothoid(length, curvature, 0.0); }

  double length() const { return length_; }
  const std::vector<PathPiece>& pieces() const { return pieces_; }
  /// The geometry at arc length s (clamped to [0, length]); O(log pieces).
  PathPoint at(double s) const;
  PathPoint end() const { return end_; }

 private:
  std::vector<PathPiece> pieces_;
  PathPoint end_;
  double length_ = 0.0;
};

}  // namespace duloc::sim
