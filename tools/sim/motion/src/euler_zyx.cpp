// w_body = E(roll, pitch) * [roll_dot, pitch_dot, yaw_dot] for R = Rz Ry Rx, and its derivative.
#include "duloc/sim/motion/euler_zyx.hpp"

#include <cmath>

namespace duloc::sim {

Eigen::Matrix3d rotationZyx(const EulerZyx& angles) {
  return (Eigen::AngleAxisd(angles.yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(angles.pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angles.roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d bodyRateZyx(const EulerZyx& angles, const EulerZyx& rates) {
  const double sp = std::sin(angles.pitch);
  const double cp = std::cos(angles.pitch);
  const double sr = std::sin(angles.roll);
  const double cr = std::cos(angles.roll);
  return Eigen::Vector3d(rates.roll - rates.yaw * sp, rates.pitch * cr + rates.yaw * cp * sr,
                         -rates.pitch * sr + rates.yaw * cp * cr);
}

Eigen::Vector3d bodyAccelZyx(const EulerZyx& angles, const EulerZyx& rates,
                             const EulerZyx& accels) {
  const double sp = std::sin(angles.pitch);
  const double cp = std::cos(angles.pitch);
  const double sr = std::sin(angles.roll);
  const double cr = std::cos(angles.roll);
  const double dr = rates.roll;
  const double dp = rates.pitch;
  const double dy = rates.yaw;
  return Eigen::Vector3d(accels.roll - accels.yaw * sp - dy * dp * cp,
                         accels.pitch * cr - dp * dr * sr + accels.yaw * cp * sr -
                             dy * dp * sp * sr + dy * dr * cp * cr,
                         -accels.pitch * sr - dp * dr * cr + accels.yaw * cp * cr -
                             dy * dp * sp * cr - dy * dr * cp * sr);
}

}  // namespace duloc::sim
