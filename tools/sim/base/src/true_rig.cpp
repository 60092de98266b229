// Mount errors of a real build drawn per vehicle.
#include "duloc/sim/true_rig.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "duloc/sim/require_finite.hpp"

namespace duloc::sim {
namespace {

Eigen::Vector3d gaussian3(std::mt19937_64& rng, double sigma) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const double x = normal(rng);
  const double y = normal(rng);
  const double z = normal(rng);
  return sigma * Eigen::Vector3d(x, y, z);
}

Eigen::Isometry3d drawMount(const Eigen::Isometry3d& T_nominal, double rotation_sigma,
                            double translation_sigma, std::mt19937_64& rng) {
  const Eigen::Vector3d dtheta = gaussian3(rng, rotation_sigma);
  const Eigen::Vector3d dp = gaussian3(rng, translation_sigma);
  return perturbMount(T_nominal, dtheta, dp);
}

}  // namespace

void MountTolerance::validate() const {
  requireNonNegative(imu_rotation_sigma_rad, "MountTolerance.imu_rotation_sigma_rad");
  requireNonNegative(imu_translation_sigma_m, "MountTolerance.imu_translation_sigma_m");
  requireNonNegative(head_rotation_sigma_rad, "MountTolerance.head_rotation_sigma_rad");
  requireNonNegative(head_translation_sigma_m, "MountTolerance.head_translation_sigma_m");
}

Eigen::Isometry3d perturbMount(const Eigen::Isometry3d& T_nominal, const Eigen::Vector3d& dtheta,
                               const Eigen::Vector3d& dp) {
  Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
  const double angle = dtheta.norm();
  if (angle > 0.0) delta.linear() = Eigen::AngleAxisd(angle, dtheta / angle).toRotationMatrix();
  delta.translation() = dp;
  return T_nominal * delta;
}

MountError mountError(const Eigen::Isometry3d& T_nominal, const Eigen::Isometry3d& T_true) {
  const Eigen::Isometry3d delta = T_nominal.inverse() * T_true;
  const Eigen::AngleAxisd axis_angle(delta.rotation());
  MountError error;
  error.dtheta = axis_angle.angle() * axis_angle.axis();
  error.dp = delta.translation();
  return error;
}

VehicleRig drawTrueRig(const VehicleRig& nominal, const MountTolerance& tolerance,
                       std::uint64_t seed) {
  tolerance.validate();
  std::mt19937_64 rng(seed ^ 0xca11b4a7e0ULL);
  VehicleRig rig = nominal;
  rig.T_lidar_imu = drawMount(nominal.T_lidar_imu, tolerance.imu_rotation_sigma_rad,
                              tolerance.imu_translation_sigma_m, rng);
  for (LidarHeadMount& head : rig.heads) {
    head.T_lidar_head = drawMount(head.T_lidar_head, tolerance.head_rotation_sigma_rad,
                                  tolerance.head_translation_sigma_m, rng);
  }
  return rig;
}

}  // namespace duloc::sim
