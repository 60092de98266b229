// Voxel planes on synthetic geometry with a known answer: tilted noisy planes (normal within
// 1 deg, thickness near the noise), lines and blobs (low planarity), voxel bookkeeping.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/common/angles.hpp"
#include "duloc/map_tiles/plane_fit.hpp"
#include "duloc/map_tiles/tile_error.hpp"
#include "tiles_test_support.hpp"

namespace duloc::map_tiles {
namespace {

double angleDeg(const VoxelPlane& plane, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d n(plane.normal[0], plane.normal[1], plane.normal[2]);
  return radToDeg(std::acos(std::min(1.0, std::abs(n.dot(normal.normalized())))));
}

struct PlaneCase {
  Eigen::Vector3d normal;
  double sigma_m;
};

class PlaneFitOnSyntheticPlanes : public ::testing::TestWithParam<PlaneCase> {};

TEST_P(PlaneFitOnSyntheticPlanes, RecoversNormalThicknessAndPlanarity) {
  const PlaneCase c = GetParam();
  const Eigen::Vector3d centre(312.5, -87.25, 4.0);
  const auto points = test::planePoints(centre, c.normal, 0.8, c.sigma_m, 400, 42);
  VoxelPlane plane;
  ASSERT_TRUE(fitPlane(points, plane));
  EXPECT_LT(angleDeg(plane, c.normal), 1.0);
  EXPECT_NEAR(plane.thickness_m, c.sigma_m, 0.15 * c.sigma_m + 1e-4);
  EXPECT_GT(plane.planarity, 0.8);
  EXPECT_LE(plane.planarity, 1.0f);
  EXPECT_NEAR(plane.centroid[0], centre.x(), 0.05);
  EXPECT_NEAR(plane.centroid[1], centre.y(), 0.05);
  EXPECT_NEAR(plane.centroid[2], centre.z(), 0.05);
  EXPECT_EQ(plane.point_count, 400u);
  const double norm =
      std::sqrt(plane.normal[0] * plane.normal[0] + plane.normal[1] * plane.normal[1] +
                plane.normal[2] * plane.normal[2]);
  EXPECT_NEAR(norm, 1.0, 1e-5);
  EXPECT_GE(plane.normal[2], 0.0f);  // oriented upwards
}

INSTANTIATE_TEST_SUITE_P(Orientations, PlaneFitOnSyntheticPlanes,
                         ::testing::Values(PlaneCase{{0, 0, 1}, 0.01}, PlaneCase{{0, 0, -1}, 0.02},
                                           PlaneCase{{1, 0, 0}, 0.01},
                                           PlaneCase{{0.3, -0.2, 0.93}, 0.005},
                                           PlaneCase{{-0.7, 0.7, 0.1}, 0.03},
                                           PlaneCase{{0.2, 0.9, -0.4}, 0.01}));

TEST(PlaneFit, LinesAndBlobsAreNotPlanar) {
  std::mt19937 rng(3);
  std::normal_distribution<double> tiny(0.0, 0.003);
  std::uniform_real_distribution<double> along(0.0, 0.9);
  std::vector<TilePoint> line, blob;
  for (int i = 0; i < 200; ++i) {
    line.push_back({static_cast<float>(10.0 + along(rng)), static_cast<float>(5.0 + tiny(rng)),
                    static_cast<float>(1.0 + tiny(rng)), 0.0f});
    blob.push_back({static_cast<float>(along(rng)), static_cast<float>(along(rng)),
                    static_cast<float>(along(rng)), 0.0f});
  }
  VoxelPlane plane;
  ASSERT_TRUE(fitPlane(line, plane));
  EXPECT_LT(plane.planarity, 0.05);
  ASSERT_TRUE(fitPlane(blob, plane));
  EXPECT_LT(plane.planarity, 0.3);
  EXPECT_GT(plane.thickness_m, 0.15);
}

TEST(PlaneFit, DegenerateInputGivesNoPlane) {
  VoxelPlane plane;
  EXPECT_FALSE(fitPlane({}, plane));
  EXPECT_FALSE(fitPlane({{1, 1, 1, 0}, {2, 2, 2, 0}}, plane));
  EXPECT_FALSE(fitPlane(std::vector<TilePoint>(10, TilePoint{1, 2, 3, 0}), plane));
}

TEST(PlaneFit, OnePlanePerVoxelWithEnoughPoints) {
  // Ground over 4 x 4 voxels, plus a voxel holding a 3-point vertical line.
  std::vector<TilePoint> points =
      test::planePoints({2.0, 2.0, 0.3}, {0, 0, 1}, 3.98, 0.01, 6000, 5);
  for (int i = 0; i < 3; ++i) points.push_back({10.5f, 10.5f, 0.1f * static_cast<float>(i), 0.0f});
  PlaneFitParams params;
  const std::vector<VoxelPlane> planes = fitVoxelPlanes(points, params);
  ASSERT_EQ(planes.size(), 16u);  // x, y in [0.01, 3.99] -> 4 x 4 voxels at z in [0, 1)
  std::uint32_t total = 0;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const VoxelPlane& p = planes[i];
    if (i > 0) {
      EXPECT_LT(planes[i - 1].key, p.key);
    }
    EXPECT_EQ(p.key.z, 0);
    EXPECT_GE(p.key.x, 0);
    EXPECT_LE(p.key.x, 3);
    EXPECT_LT(angleDeg(p, {0, 0, 1}), 2.0);
    EXPECT_EQ(voxelKeyOf(TilePoint{p.centroid[0], p.centroid[1], p.centroid[2], 0}, 1.0), p.key);
    total += p.point_count;
  }
  EXPECT_EQ(total, 6000u);
  params.min_points = 3;
  EXPECT_EQ(fitVoxelPlanes(points, params).size(), 17u);
  params.min_planarity = 0.5;  // drops the line, keeps the ground
  EXPECT_EQ(fitVoxelPlanes(points, params).size(), 16u);
}

TEST(PlaneFit, ParamsAreValidated) {
  PlaneFitParams bad;
  bad.voxel_size_m = 0.0;
  EXPECT_THROW(validate(bad), TileError);
  bad = PlaneFitParams{};
  bad.min_points = 2;
  EXPECT_THROW(validate(bad), TileError);
  bad = PlaneFitParams{};
  bad.min_planarity = 1.5;
  EXPECT_THROW(validate(bad), TileError);
}

TEST(PlaneFit, VoxelKeysFloorNegativeCoordinates) {
  EXPECT_EQ(voxelKeyOf(TilePoint{-0.5f, 0.5f, -1.0f, 0}, 1.0), (VoxelKey{-1, 0, -1}));
  EXPECT_EQ(voxelKeyOf(TilePoint{2.49f, -2.51f, 0.0f, 0}, 0.5), (VoxelKey{4, -6, 0}));
}

}  // namespace
}  // namespace duloc::map_tiles
