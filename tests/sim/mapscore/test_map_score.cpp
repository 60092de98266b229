// duloc-mapscore's measure: points sampled on the true surfaces of a generated yard score ~0,
// the same points moved 5 cm along the surface normal score 5 cm.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "duloc/sim/mapscore/map_score.hpp"
#include "duloc/sim/world/world_generator.hpp"
#include "duloc/sim/world/world_layout.hpp"

namespace duloc::sim {
namespace {

struct SurfaceSample {
  Eigen::Vector3d p;
  Eigen::Vector3d normal;
};

/// True when nothing but the sample's own surface lies within 0.3 m of it along its normal, so
/// that a displacement of up to 0.3 m has one right answer.
bool unambiguous(const World& world, const SurfaceSample& sample) {
  const Eigen::Vector3d q = sample.p + 0.3 * sample.normal;
  for (const WorldObject& object : world.objects) {
    for (const Shape& shape : object.shapes) {
      if (shapeSurfaceDistance(shape, q) < 0.3 - 1e-9) return false;
    }
  }
  return q.z() - world.terrain.height(q.x(), q.y()) > 0.29;
}

/// Points on the tops of boxes (away from their edges) and on open ground, with their normals.
std::vector<SurfaceSample> sampleSurfaces(const World& world, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-0.6, 0.6);  // the inner 60 % of a half size
  std::vector<SurfaceSample> samples;
  for (const WorldObject& object : world.objects) {
    for (const Shape& shape : object.shapes) {
      if (shape.type != ShapeType::kBox || shape.size.head<2>().minCoeff() < 0.5) continue;
      const double c = std::cos(shape.yaw);
      const double s = std::sin(shape.yaw);
      for (int k = 0; k < 4; ++k) {
        const double a = unit(random) * 0.5 * shape.size.x();
        const double b = unit(random) * 0.5 * shape.size.y();
        const Eigen::Vector3d p =
            shape.centre + Eigen::Vector3d(c * a - s * b, s * a + c * b, 0.5 * shape.size.z());
        const SurfaceSample sample{p, Eigen::Vector3d::UnitZ()};
        if (unambiguous(world, sample)) samples.push_back(sample);
      }
    }
  }
  std::uniform_real_distribution<double> x(world.bounds.min().x(), world.bounds.max().x());
  std::uniform_real_distribution<double> y(world.bounds.min().y(), world.bounds.max().y());
  for (int k = 0; k < 5000; ++k) {
    const double px = x(random);
    const double py = y(random);
    const SurfaceSample sample{Eigen::Vector3d(px, py, world.terrain.height(px, py)),
                               world.terrain.normal(px, py)};
    if (unambiguous(world, sample)) samples.push_back(sample);
  }
  return samples;
}

TEST(MapScore, PointsOnTheTrueSurfacesScoreZero) {
  const World world = generateWorld(WorldPreset::kYard, 3);
  const SurfaceDistance surfaces(world);
  std::vector<Eigen::Vector3d> points;
  for (const SurfaceSample& sample : sampleSurfaces(world, 1)) points.push_back(sample.p);
  ASSERT_GT(points.size(), 3000u);
  const MapScore score = scoreMap(points, surfaces);
  EXPECT_LT(score.p99_m, 1e-6);
  EXPECT_DOUBLE_EQ(score.within_5cm, 1.0);
  EXPECT_EQ(score.points, points.size());
}

TEST(MapScore, PointsFiveCentimetresOffTheSurfaceScoreFiveCentimetres) {
  const World world = generateWorld(WorldPreset::kYard, 3);
  const SurfaceDistance surfaces(world);
  std::vector<Eigen::Vector3d> points;
  for (const SurfaceSample& sample : sampleSurfaces(world, 2))
    points.push_back(sample.p + 0.05 * sample.normal);
  const MapScore score = scoreMap(points, surfaces);
  EXPECT_NEAR(score.p50_m, 0.05, 1e-5);
  EXPECT_NEAR(score.p99_m, 0.05, 1e-5);
  EXPECT_NEAR(score.mean_m, 0.05, 1e-5);
  EXPECT_DOUBLE_EQ(score.within_10cm, 1.0);
  EXPECT_EQ(score.toJson().at("p95_m").get<double>(), score.p95_m);
}

TEST(MapScore, DistanceToABoxAndACylinderFromInsideAndOutside) {
  const Shape box =
      boxShape(Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d(4.0, 2.0, 2.0), 0.5 * M_PI);
  EXPECT_NEAR(shapeSurfaceDistance(box, Eigen::Vector3d(0.0, 2.3, 1.0)), 0.3,
              1e-12);  // yawed: long side on y
  EXPECT_NEAR(shapeSurfaceDistance(box, Eigen::Vector3d(0.0, 0.0, 1.2)), 0.8,
              1e-12);  // inside, nearest face x
  EXPECT_NEAR(shapeSurfaceDistance(box, Eigen::Vector3d(1.3, 2.4, 1.0)), 0.5,
              1e-12);  // corner edge 3-4-5
  const Shape post = cylinderShape(Eigen::Vector3d(5.0, 0.0, 4.0), 0.4, 8.0);
  EXPECT_NEAR(shapeSurfaceDistance(post, Eigen::Vector3d(5.5, 0.0, 4.0)), 0.3, 1e-12);
  EXPECT_NEAR(shapeSurfaceDistance(post, Eigen::Vector3d(5.0, 0.0, 8.25)), 0.25, 1e-12);
  EXPECT_THROW(scoreMap({}, SurfaceDistance(generateWorld(WorldPreset::kYard, 3))),
               std::invalid_argument);
}

}  // namespace
}  // namespace duloc::sim
