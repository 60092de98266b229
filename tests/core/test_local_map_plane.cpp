// fitPlane: recovers a plane's normal from a few noisy neighbours, rejects corners, edges, lines
// and outliers, and gives the local map's planes on a densely sampled ground-and-wall scene.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include "duloc/common/angles.hpp"
#include "duloc/core/local_map.hpp"
#include "duloc/core/local_map_plane.hpp"

namespace duloc::core {
namespace {

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // Normals have no sign: the angle between the lines.
  return radToDeg(std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))));
}

/// n points on the plane (normal, through origin) within a square patch of half-size `half`.
std::vector<Eigen::Vector3d> planePatch(const Eigen::Vector3d& normal,
                                        const Eigen::Vector3d& origin, double half, double noise,
                                        std::size_t n, std::mt19937& rng) {
  const Eigen::Vector3d u = normal.unitOrthogonal();
  const Eigen::Vector3d v = normal.cross(u);
  std::uniform_real_distribution<double> along(-half, half);
  std::normal_distribution<double> off(0.0, noise);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < n; ++i) {
    points.push_back(origin + along(rng) * u + along(rng) * v +
                     (noise > 0.0 ? off(rng) : 0.0) * normal);
  }
  return points;
}

TEST(FitPlane, RecoversTheNormalOfRandomPlanes) {
  std::mt19937 rng(21);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d normal = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Eigen::Vector3d origin(100.0 * gauss(rng), 100.0 * gauss(rng), 3.0 * gauss(rng));
    const bool noisy = trial % 2 == 1;
    // Noise-free: five points as the local map gives them. Noisy: 3 mm over a 0.6 m patch.
    const auto points = noisy ? planePatch(normal, origin, 0.3, 0.003, 20, rng)
                              : planePatch(normal, origin, 0.15, 0.0, 5, rng);
    const std::optional<PlaneFit> fit = fitPlane(points);
    ASSERT_TRUE(fit.has_value()) << "trial " << trial;
    EXPECT_NEAR(fit->plane.normal.norm(), 1.0, 1e-12);
    EXPECT_LT(angleDeg(fit->plane.normal, normal), noisy ? 1.0 : 1e-4) << "trial " << trial;
    EXPECT_LT(std::abs(normal.dot(fit->plane.point - origin)), noisy ? 0.003 : 1e-9);
    if (noisy) {
      EXPECT_GT(fit->rms, 0.001);
      EXPECT_LT(fit->rms, 0.006);
    } else {
      EXPECT_LT(fit->rms, 1e-9);
    }
    EXPECT_GE(fit->max_distance, fit->rms);
  }
}

TEST(FitPlane, RejectsEdgesAndCorners) {
  // Each face holds a point within 0.1 m of the edge and one 0.5-0.7 m from it, so a plane within
  // 0.1 m of both is within ~20 deg of that face: no plane can be that close to two faces at 90
  // deg.
  const std::vector<Eigen::Vector3d> edge{
      {0.05, 0.0, 0.0}, {0.6, 0.1, 0.0}, {0.3, -0.1, 0.0}, {0.0, 0.1, 0.08}, {0.0, -0.1, 0.55}};
  EXPECT_FALSE(fitPlane(edge).has_value());
  // A box corner: a near and a far point on each of three faces.
  const std::vector<Eigen::Vector3d> corner{{0.05, 0.1, 0.0}, {0.6, 0.5, 0.0},  {0.0, 0.05, 0.1},
                                            {0.0, 0.5, 0.6},  {0.1, 0.0, 0.05}, {0.5, 0.0, 0.6}};
  EXPECT_FALSE(fitPlane(corner).has_value());

  // Random edges: a wide triangle on one face pins any plane within 0.1 m of it to within ~40 deg
  // of that face, and then two points 0.4-0.7 m up the other face are more than 0.1 m off it.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  std::uniform_real_distribution<double> up(0.4, 0.7);
  std::uniform_real_distribution<double> along(-0.3, 0.3);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Eigen::Vector3d> points{{0.1 + jitter(rng), -0.25 + jitter(rng), 0.0},
                                        {0.1 + jitter(rng), 0.25 + jitter(rng), 0.0},
                                        {0.6 + jitter(rng), jitter(rng), 0.0},
                                        {0.0, along(rng), up(rng)},
                                        {0.0, along(rng), up(rng)}};
    if (trial % 2 == 1) {
      for (Eigen::Vector3d& p : points) std::swap(p.x(), p.z());  // the triangle on the wall
    }
    EXPECT_FALSE(fitPlane(points).has_value()) << "trial " << trial;
    // Unfolded onto one face the same neighbourhood is a plane: the rejection is the edge's doing.
    for (Eigen::Vector3d& p : points) p = Eigen::Vector3d(std::max(p.x(), p.z()), p.y(), 0.0);
    EXPECT_TRUE(fitPlane(points).has_value()) << "trial " << trial;
  }
}

TEST(FitPlane, RejectsTooFewCollinearAndOffPlanePoints) {
  const std::vector<Eigen::Vector3d> flat{
      {0, 0, 0}, {0.2, 0, 0}, {0, 0.2, 0}, {0.2, 0.2, 0}, {0.1, 0.1, 0}};
  ASSERT_TRUE(fitPlane(flat).has_value());
  EXPECT_LT(angleDeg(fitPlane(flat)->plane.normal, Eigen::Vector3d::UnitZ()), 1e-6);

  EXPECT_FALSE(fitPlane({flat.begin(), flat.begin() + 4}).has_value());  // min_points = 5
  PlaneFitParams three;
  three.min_points = 3;
  EXPECT_TRUE(fitPlane({flat.begin(), flat.begin() + 3}, three).has_value());

  const std::vector<Eigen::Vector3d> line{
      {0, 0, 0}, {0.1, 0.1, 0.1}, {0.2, 0.2, 0.2}, {0.3, 0.3, 0.3}, {0.4, 0.4, 0.4}};
  EXPECT_FALSE(fitPlane(line).has_value());

  // One point lifted: rejected once it is off the fitted plane by more than 0.1 m.
  std::vector<Eigen::Vector3d> lifted = flat;
  lifted[4].z() = 0.1;  // 0.08 m off the plane through all five
  ASSERT_TRUE(fitPlane(lifted).has_value());
  EXPECT_NEAR(fitPlane(lifted)->max_distance, 0.08, 1e-9);
  lifted[4].z() = 0.15;  // 0.12 m off
  EXPECT_FALSE(fitPlane(lifted).has_value());
  PlaneFitParams loose;
  loose.max_point_distance = 0.2;
  EXPECT_TRUE(fitPlane(lifted, loose).has_value());

  PlaneFitParams bad;
  bad.min_points = 2;
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(FitPlane, LocalMapPlanesOfAGroundAndWallScene) {
  // Ground z = 0 and a wall x = 5, sampled densely as registered sweeps would be.
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 60000; ++i) points.emplace_back(5.0 * u(rng), -5.0 + 10.0 * u(rng), 0.0);
  for (int i = 0; i < 30000; ++i) points.emplace_back(5.0, -5.0 + 10.0 * u(rng), 3.0 * u(rng));
  LocalMap map;
  map.insert(points, Eigen::Vector3d(2.0, 0.0, 1.0), 0);

  std::vector<Eigen::Vector3d> neighbours;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d on_ground(0.5 + 3.5 * u(rng), -4.0 + 8.0 * u(rng), 0.02);
    ASSERT_EQ(map.nearest(on_ground, 5, 1.0, neighbours), 5u);
    const auto g = fitPlane(neighbours);
    ASSERT_TRUE(g.has_value());
    EXPECT_LT(angleDeg(g->plane.normal, Eigen::Vector3d::UnitZ()), 1.0);

    const Eigen::Vector3d on_wall(4.97, -4.0 + 8.0 * u(rng), 0.7 + 2.0 * u(rng));
    ASSERT_EQ(map.nearest(on_wall, 5, 1.0, neighbours), 5u);
    const auto w = fitPlane(neighbours);
    ASSERT_TRUE(w.has_value());
    EXPECT_LT(angleDeg(w->plane.normal, Eigen::Vector3d::UnitX()), 1.0);
  }
}

}  // namespace
}  // namespace duloc::core
