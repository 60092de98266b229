// The drawn true rig: mount errors over many vehicles have the configured sigma per axis, the
// error round-trips through mountError, and a zero tolerance gives the nominal rig.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "duloc/sim/true_rig.hpp"

namespace duloc::sim {
namespace {

// Sample standard deviation of each of the 3 axes, pooled: 3 n draws.
double pooledSigma(const std::vector<Eigen::Vector3d>& values) {
  double sum = 0.0;
  for (const Eigen::Vector3d& v : values) sum += v.squaredNorm();
  return std::sqrt(sum / (3.0 * static_cast<double>(values.size())));
}

TEST(TrueRig, MountErrorsHaveTheConfiguredSigma) {
  const VehicleRig nominal;
  const MountTolerance tolerance;
  constexpr int kVehicles = 4000;  // 12000 draws per quantity: sigma within ~0.65 % (1 sigma)
  std::vector<Eigen::Vector3d> imu_rotation, imu_translation, head_rotation, head_translation;
  for (int v = 0; v < kVehicles; ++v) {
    const VehicleRig rig = drawTrueRig(nominal, tolerance, 1000 + static_cast<std::uint64_t>(v));
    const MountError imu = mountError(nominal.T_lidar_imu, rig.T_lidar_imu);
    imu_rotation.push_back(imu.dtheta);
    imu_translation.push_back(imu.dp);
    for (std::size_t h = 0; h < 2; ++h) {
      const MountError head = mountError(nominal.heads[h].T_lidar_head, rig.heads[h].T_lidar_head);
      head_rotation.push_back(head.dtheta);
      head_translation.push_back(head.dp);
    }
  }
  // 5 % is ~7 standard errors: a wrong sigma (or a missing axis) fails, chance does not.
  EXPECT_NEAR(pooledSigma(imu_rotation), tolerance.imu_rotation_sigma_rad,
              0.05 * tolerance.imu_rotation_sigma_rad);
  EXPECT_NEAR(pooledSigma(imu_translation), tolerance.imu_translation_sigma_m,
              0.05 * tolerance.imu_translation_sigma_m);
  EXPECT_NEAR(pooledSigma(head_rotation), tolerance.head_rotation_sigma_rad,
              0.05 * tolerance.head_rotation_sigma_rad);
  EXPECT_NEAR(pooledSigma(head_translation), tolerance.head_translation_sigma_m,
              0.05 * tolerance.head_translation_sigma_m);
  // Each axis on its own too (no axis left out).
  for (int axis = 0; axis < 3; ++axis) {
    double sum = 0.0;
    for (const Eigen::Vector3d& v : imu_rotation) sum += v(axis) * v(axis);
    EXPECT_NEAR(std::sqrt(sum / kVehicles), tolerance.imu_rotation_sigma_rad,
                0.06 * tolerance.imu_rotation_sigma_rad);
  }
}

TEST(TrueRig, PerturbAndMountErrorAreInverse) {
  const VehicleRig nominal;
  const Eigen::Vector3d dtheta(0.004, -0.002, 0.003);
  const Eigen::Vector3d dp(0.01, -0.02, 0.015);
  const Eigen::Isometry3d T = perturbMount(nominal.heads[1].T_lidar_head, dtheta, dp);
  const MountError error = mountError(nominal.heads[1].T_lidar_head, T);
  EXPECT_TRUE(error.dtheta.isApprox(dtheta, 1e-9));
  EXPECT_TRUE(error.dp.isApprox(dp, 1e-12));
}

TEST(TrueRig, DeterministicPerSeedAndNominalWithoutTolerance) {
  const VehicleRig nominal;
  const MountTolerance tolerance;
  EXPECT_TRUE(drawTrueRig(nominal, tolerance, 7)
                  .T_lidar_imu.isApprox(drawTrueRig(nominal, tolerance, 7).T_lidar_imu, 0.0));
  EXPECT_FALSE(drawTrueRig(nominal, tolerance, 7)
                   .T_lidar_imu.isApprox(drawTrueRig(nominal, tolerance, 8).T_lidar_imu));
  const MountTolerance none{0.0, 0.0, 0.0, 0.0};
  const VehicleRig same = drawTrueRig(nominal, none, 7);
  EXPECT_TRUE(same.T_lidar_imu.isApprox(nominal.T_lidar_imu, 0.0));
  EXPECT_TRUE(same.heads[0].T_lidar_head.isApprox(nominal.heads[0].T_lidar_head, 0.0));
  MountTolerance bad;
  bad.head_translation_sigma_m = -1.0;
  EXPECT_THROW(drawTrueRig(nominal, bad, 1), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::sim
