// The map builder on a ray-cast scene: a vehicle that drives past the moving sensor is removed,
// the ground, a wall, a parked container and a thin pole stay, and the stages run in order.
#include <gtest/gtest.h>

#include <map>

#include "duloc/mapbuild/map_builder.hpp"
#include "synthetic_scene.hpp"

namespace duloc::mapbuild {
namespace {

using testing::Box;
using testing::Scene;

constexpr std::uint32_t kWall = 1;
constexpr std::uint32_t kContainer = 2;
constexpr std::uint32_t kPole = 3;
constexpr std::uint32_t kVehicle = 10;

Scene sceneAt(int sweep) {
  Scene scene;
  scene.boxes.push_back({{-40.0F, 15.0F, 0.0F}, {40.0F, 16.0F, 4.0F}, kWall});
  scene.boxes.push_back({{20.0F, -10.0F, 0.0F}, {26.0F, -7.5F, 2.6F}, kContainer});
  scene.boxes.push_back({{5.0F, 5.0F, 0.0F}, {5.2F, 5.2F, 6.0F}, kPole});
  // A 10 m vehicle overtaking the sensor in the next lane, 1.5 m/s faster.
  const float x = -25.0F + 2.5F * static_cast<float>(sweep);
  scene.boxes.push_back({{x - 5.0F, 7.0F, 0.0F}, {x + 5.0F, 9.5F, 1.7F}, kVehicle});
  return scene;
}

Eigen::Vector3f sensorAt(int sweep) {
  return {-20.0F + 1.0F * static_cast<float>(sweep), 0.0F, 1.9F};
}

struct Scan {
  DeskewedSweep sweep;
  std::vector<std::uint32_t> ids;
};

std::vector<Scan> survey(int sweeps) {
  std::vector<Scan> scans(static_cast<std::size_t>(sweeps));
  for (int k = 0; k < sweeps; ++k) {
    auto& scan = scans[static_cast<std::size_t>(k)];
    scan.sweep = testing::scan(sceneAt(k), sensorAt(k), testing::ScanPattern{}, &scan.ids);
  }
  return scans;
}

TEST(MapBuilder, RemovesAPassingVehicleAndKeepsTheStaticScene) {
  const std::vector<Scan> scans = survey(40);
  MapBuilder builder;
  for (const Scan& scan : scans) builder.addOccupancy(scan.sweep);
  for (const Scan& scan : scans) builder.addFreeSpace(scan.sweep);
  std::map<std::uint32_t, std::size_t> total;
  std::map<std::uint32_t, std::size_t> removed;
  std::size_t vehicle_above_band = 0;
  std::size_t vehicle_above_band_removed = 0;
  std::size_t flagged = 0;
  std::size_t points = 0;
  std::size_t static_even = 0;
  for (const Scan& scan : scans) {
    const std::vector<std::uint8_t> dynamic = builder.accumulate(scan.sweep);
    ASSERT_EQ(dynamic.size(), scan.sweep.size());
    points += scan.sweep.size();
    for (std::size_t i = 0; i < dynamic.size(); ++i) {
      ++total[scan.ids[i]];
      removed[scan.ids[i]] += dynamic[i];
      flagged += dynamic[i];
      if (dynamic[i] == 0 && scan.sweep.source_index[i] % 2 == 0) ++static_even;
      if (scan.ids[i] == kVehicle && scan.sweep.p_map[i].z() > 0.3F) {
        ++vehicle_above_band;
        vehicle_above_band_removed += dynamic[i];
      }
    }
  }
  ASSERT_GT(vehicle_above_band, 2000u);
  EXPECT_GT(
      static_cast<double>(vehicle_above_band_removed) / static_cast<double>(vehicle_above_band),
      0.9);
  for (const std::uint32_t id : {0U, kWall, kContainer, kPole}) {
    ASSERT_GT(total[id], 100u) << "object " << id;
    EXPECT_LT(static_cast<double>(removed[id]) / static_cast<double>(total[id]), 0.01)
        << "object " << id;
  }
  EXPECT_EQ(builder.stats().points_in, points);
  EXPECT_EQ(builder.stats().points_dynamic, flagged);

  // Interval sampling (k = 2) keeps the static points of even index in their sweep.
  const std::size_t sampled = builder.stats().points_sampled;
  EXPECT_EQ(sampled, static_even);
  const PointMap map = builder.finish();
  EXPECT_EQ(builder.stats().points_out, map.size());
  EXPECT_LT(map.size(), sampled);
  std::size_t on_pole = 0;
  std::size_t on_vehicle_path_above_band = 0;
  for (const Eigen::Vector3f& p : map.points) {
    if (p.x() > 4.9F && p.x() < 5.3F && p.y() > 4.9F && p.y() < 5.3F && p.z() > 0.5F) ++on_pole;
    if (p.y() > 7.05F && p.y() < 9.45F && p.z() > 0.4F) ++on_vehicle_path_above_band;
  }
  EXPECT_GT(on_pole, 20u);
  EXPECT_LT(on_vehicle_path_above_band, 20u);
}

TEST(MapBuilder, RunsItsStagesInOrder) {
  const std::vector<Scan> scans = survey(2);
  MapBuilder builder;
  builder.addOccupancy(scans[0].sweep);
  builder.addFreeSpace(scans[0].sweep);
  EXPECT_THROW(builder.addOccupancy(scans[1].sweep), std::logic_error);
  EXPECT_THROW(builder.addFreeSpace(scans[1].sweep), std::logic_error)
      << "more sweeps than stage 1 had";
  builder.accumulate(scans[0].sweep);
  EXPECT_THROW(builder.addFreeSpace(scans[0].sweep), std::logic_error);
  builder.finish();
  EXPECT_THROW(builder.finish(), std::logic_error);
  EXPECT_THROW(builder.accumulate(scans[0].sweep), std::logic_error);

  MapBuilderParams bad;
  bad.interval = 0;
  EXPECT_THROW(MapBuilder{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace duloc::mapbuild
