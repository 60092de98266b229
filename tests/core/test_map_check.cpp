// The prior-map consistency check on a synthetic world of planes with a known pose error.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "duloc/common/angles.hpp"
#include "duloc/core/map_check.hpp"

namespace duloc::core {
namespace {

PriorPlane planeAt(const Eigen::Vector3f& centroid, const Eigen::Vector3f& normal) {
  PriorPlane plane;
  plane.centroid = centroid;
  plane.normal = normal;
  plane.planarity = 0.9F;
  plane.point_count = 50;
  plane.thickness = 0.02F;
  return plane;
}

/// A 41 m x 41 m yard: ground at z = 0.5, walls at x, y = +-20.5 and a 4 m container at
/// (6.5, 8.5); planes on the centres of 1 m voxels, as the tiler makes them.
struct PlaneWorld {
  PriorMap map;
  std::vector<Eigen::Vector3d> surface;  ///< points on the surfaces, in `map`

  PlaneWorld() {
    std::vector<PriorPlane> planes;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = -20; i <= 20; ++i) {
      for (int j = -20; j <= 20; ++j) {
        planes.push_back(planeAt({static_cast<float>(i) + 0.5F, static_cast<float>(j) + 0.5F, 0.5F},
                                 Eigen::Vector3f::UnitZ()));
      }
      for (int z = 0; z < 4; ++z) {
        const float c = static_cast<float>(i) + 0.5F;
        const float h = static_cast<float>(z) + 0.5F;
        planes.push_back(planeAt({20.5F, c, h}, -Eigen::Vector3f::UnitX()));
        planes.push_back(planeAt({-20.5F, c, h}, Eigen::Vector3f::UnitX()));
        planes.push_back(planeAt({c, 20.5F, h}, -Eigen::Vector3f::UnitY()));
        planes.push_back(planeAt({c, -20.5F, h}, Eigen::Vector3f::UnitY()));
      }
    }
    for (int k = 0; k < 4; ++k) {  // the container's west and south faces
      for (int z = 0; z < 3; ++z) {
        planes.push_back(planeAt({6.5F, 8.5F + static_cast<float>(k), static_cast<float>(z) + 0.5F},
                                 -Eigen::Vector3f::UnitX()));
        planes.push_back(planeAt({6.5F + static_cast<float>(k), 8.5F, static_cast<float>(z) + 0.5F},
                                 -Eigen::Vector3f::UnitY()));
      }
    }
    map.setTile(1, planes);
    for (int n = 0; n < 3000; ++n) {
      const double a = -20.4 + 40.8 * u(rng);
      const double z = 0.5 + 3.0 * u(rng);
      switch (n % 6) {
        case 0:
          surface.emplace_back(a, -20.4 + 40.8 * u(rng), 0.5);
          break;
        case 1:
          surface.emplace_back(20.5, a, z);
          break;
        case 2:
          surface.emplace_back(-20.5, a, z);
          break;
        case 3:
          surface.emplace_back(a, 20.5, z);
          break;
        case 4:
          surface.emplace_back(a, -20.5, z);
          break;
        default:
          surface.emplace_back(6.5, 8.5 + 3.0 * u(rng), 0.5 + 2.5 * u(rng));
          break;
      }
    }
  }

  /// The surface seen from the true pose, in the `lidar` frame.
  std::vector<TimedPoint> sweep(const Eigen::Isometry3d& T_map_imu_true,
                                const Eigen::Isometry3d& T_imu_lidar) const {
    std::vector<TimedPoint> points;
    const Eigen::Isometry3d T_lidar_map = (T_map_imu_true * T_imu_lidar).inverse();
    for (const Eigen::Vector3d& p : surface) points.push_back({T_lidar_map * p, 0.0});
    return points;
  }
};

Eigen::Isometry3d pose(double x, double y, double yaw) {
  return Eigen::Translation3d(x, y, 1.2) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
}

const Eigen::Isometry3d kImuLidar(Eigen::Translation3d(-0.6, 0.2, 0.35));

TEST(MapCheck, RecoversAnOffsetOfFortyCentimetresAndOneDegree) {
  const PlaneWorld world;
  const Eigen::Isometry3d truth = pose(1.0, -2.0, 0.3);
  const auto points = world.sweep(truth, kImuLidar);
  const Eigen::Isometry3d estimate = Eigen::Translation3d(0.3, -0.26, 0.0) * truth *
                                     Eigen::AngleAxisd(1.0 * kRadPerDeg, Eigen::Vector3d::UnitZ());
  const MapCheckResult result = checkAgainstPriorMap(points, estimate, kImuLidar, world.map);
  ASSERT_TRUE(result.valid);
  EXPECT_FALSE(result.degenerate);
  EXPECT_LE(result.points, 300);
  const Eigen::Isometry3d aligned = result.correction * estimate;
  EXPECT_LT((aligned.translation() - truth.translation()).norm(), 0.03);
  const Eigen::Vector3d expected_offset = truth.translation() - estimate.translation();
  EXPECT_NEAR(result.offset_m, expected_offset.head<2>().norm(), 0.03);
  EXPECT_NEAR(result.offset_m, 0.4, 0.04);
  EXPECT_NEAR(result.yaw_rad, -1.0 * kRadPerDeg, 0.1 * kRadPerDeg);
  EXPECT_GT(result.inlier_ratio, 0.9);
}

TEST(MapCheck, NoOffsetGivesNoCorrection) {
  const PlaneWorld world;
  const Eigen::Isometry3d truth = pose(-3.0, 4.0, -1.1);
  const MapCheckResult result =
      checkAgainstPriorMap(world.sweep(truth, kImuLidar), truth, kImuLidar, world.map);
  ASSERT_TRUE(result.valid);
  EXPECT_LT(result.offset_m, 0.005);
  EXPECT_LT(std::abs(result.yaw_rad), 0.01 * kRadPerDeg);
  EXPECT_GT(result.inlier_ratio, 0.95);
  EXPECT_LT(result.residual_rms_m, 0.01);
}

TEST(MapCheck, AWrongExtrinsicShowsAsYaw) {
  // The configured extrinsic is rotated by 2 deg about z: the map sees the sweep turned.
  const PlaneWorld world;
  const Eigen::Isometry3d truth = pose(0.0, 0.0, 0.0);
  const auto points = world.sweep(truth, kImuLidar);
  const Eigen::Isometry3d wrong =
      kImuLidar * Eigen::AngleAxisd(2.0 * kRadPerDeg, Eigen::Vector3d::UnitZ());
  const MapCheckResult result = checkAgainstPriorMap(points, truth, wrong, world.map);
  ASSERT_TRUE(result.valid);
  EXPECT_NEAR(result.yaw_rad, -2.0 * kRadPerDeg, 0.2 * kRadPerDeg);
}

TEST(MapCheck, WithoutMapPlanesThereIsNoResult) {
  const PlaneWorld world;
  const PriorMap empty;
  const MapCheckResult result =
      checkAgainstPriorMap(world.sweep(pose(0, 0, 0), kImuLidar), pose(0, 0, 0), kImuLidar, empty);
  EXPECT_FALSE(result.valid);
  EXPECT_EQ(result.matches, 0);
  EXPECT_EQ(result.offset_m, 0.0);
}

TEST(MapCheck, RejectsBadParameters) {
  MapCheckParams params;
  params.max_points = 0;
  EXPECT_THROW(validate(params), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::core
