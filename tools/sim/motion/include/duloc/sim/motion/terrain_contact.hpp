// How a vehicle body sits on the ground: the plane fitted to its four wheel contacts sets roll,
// pitch and height, the heading of the path sets yaw. A rigid body on a rectangle of wheels
// filters out undulations shorter than its wheel base, as a real chassis does.
#pragma once

#include <Eigen/Core>

#include "duloc/sim/motion/euler_zyx.hpp"
#include "duloc/sim/terrain.hpp"

namespace duloc::sim {

struct TerrainContact {
  double wheel_base =
      9.0;              ///< distance between front and rear contacts [m]; 0: ground at the centre
  double track = 2.55;  ///< distance between left and right contacts [m]; 0: ground at the centre
  double origin_height = 0.85;  ///< body origin above the ground contact, along body z [m]
};

/// Body pose on the ground for a body origin above `position` (x, y) heading `yaw`.
struct GroundPose {
  double z = 0.0;  ///< height of the body origin [m]
  EulerZyx angles;
};

GroundPose groundPose(const Terrain& terrain, const TerrainContact& contact,
                      const Eigen::Vector2d& position, double yaw);

}  // namespace duloc::sim
