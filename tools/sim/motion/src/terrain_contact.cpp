// Plane through four wheel contacts (least squares on the rectangle) and the body pose on it.
#include "duloc/sim/motion/terrain_contact.hpp"

#include <cmath>

namespace duloc::sim {

GroundPose groundPose(const Terrain& terrain, const TerrainContact& contact,
                      const Eigen::Vector2d& position, double yaw) {
  const Eigen::Vector2d forward(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d left(-forward.y(), forward.x());
  double centre_height = 0.0;
  double slope_forward = 0.0;  // dz per metre along `forward`
  double slope_left = 0.0;
  if (contact.wheel_base > 0.0 && contact.track > 0.0) {
    const Eigen::Vector2d half_base = 0.5 * contact.wheel_base * forward;
    const Eigen::Vector2d half_track = 0.5 * contact.track * left;
    const auto h = [&](const Eigen::Vector2d& p) { return terrain.height(p.x(), p.y()); };
    const double front_left = h(position + half_base + half_track);
    const double front_right = h(position + half_base - half_track);
    const double rear_left = h(position - half_base + half_track);
    const double rear_right = h(position - half_base - half_track);
    centre_height = 0.25 * (front_left + front_right + rear_left + rear_right);
    slope_forward =
        (front_left + front_right - rear_left - rear_right) / (2.0 * contact.wheel_base);
    slope_left = (front_left + rear_left - front_right - rear_right) / (2.0 * contact.track);
  } else {
    const Eigen::Vector2d gradient = terrain.gradient(position.x(), position.y());
    centre_height = terrain.height(position.x(), position.y());
    slope_forward = gradient.dot(forward);
    slope_left = gradient.dot(left);
  }
  // Body z is the plane normal n = (-slope_forward, -slope_left, 1) / N in the heading frame;
  // Ry(pitch) Rx(roll) e_z = n gives the angles. The origin sits origin_height along n from the
  // contact point below it, which puts it origin_height * N above the plane at `position`.
  const double norm = std::sqrt(1.0 + slope_forward * slope_forward + slope_left * slope_left);
  GroundPose pose;
  pose.angles.yaw = yaw;
  pose.angles.pitch = -std::atan(slope_forward);
  pose.angles.roll = std::asin(slope_left / norm);
  pose.z = centre_height + contact.origin_height * norm;
  return pose;
}

}  // namespace duloc::sim
