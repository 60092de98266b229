// SO(3) exponential, logarithm and right Jacobians (closed forms with small-angle series).
#include "duloc/core/so3.hpp"

#include <cmath>

namespace duloc::core {
namespace {
constexpr double kSmallAngle = 1e-7;  // [rad] below which series expansions are exact to double
}  // namespace

Eigen::Matrix3d expSO3(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle < kSmallAngle) return Eigen::Matrix3d::Identity() + hat(rotation_vector);
  return Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
}

Eigen::Vector3d logSO3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd angle_axis(R);
  double angle = angle_axis.angle();
  Eigen::Vector3d axis = angle_axis.axis();
  if (angle > M_PI) {
    angle = 2.0 * M_PI - angle;
    axis = -axis;
  }
  return angle * axis;
}

Eigen::Matrix3d rightJacobianSO3(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  const Eigen::Matrix3d phi_hat = hat(phi);
  if (angle < 1e-5) return Eigen::Matrix3d::Identity() - 0.5 * phi_hat + phi_hat * phi_hat / 6.0;
  const double angle2 = angle * angle;
  return Eigen::Matrix3d::Identity() - (1.0 - std::cos(angle)) / angle2 * phi_hat +
         (angle - std::sin(angle)) / (angle2 * angle) * phi_hat * phi_hat;
}

Eigen::Matrix3d rightJacobianInverseSO3(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  const Eigen::Matrix3d phi_hat = hat(phi);
  if (angle < 1e-5) return Eigen::Matrix3d::Identity() + 0.5 * phi_hat + phi_hat * phi_hat / 12.0;
  const double angle2 = angle * angle;
  const double coefficient =
      1.0 / angle2 - (1.0 + std::cos(angle)) / (2.0 * angle * std::sin(angle));
  return Eigen::Matrix3d::Identity() + 0.5 * phi_hat + coefficient * phi_hat * phi_hat;
}

}  // namespace duloc::core
