// PortScene: rays find the ground and objects with their ids; instances appear, move, turn and
// disappear; ids are checked; changes need a commit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "duloc/sim/world/port_scene.hpp"
#include "duloc/sim/world/standard_prototypes.hpp"
#include "duloc/sim/world/structure_shapes.hpp"
#include "world_test_utils.hpp"

namespace duloc::sim {
namespace {

const Eigen::Vector3d kDown(0.0, 0.0, -1.0);

TEST(PortScene, RaysHitTheGroundAndObjectsWithTheirIds) {
  World world = test::makeFlatWorld();
  const std::uint32_t wall = world.addObject(
      ObjectKind::kBuilding,
      {boxShape(Eigen::Vector3d(20.0, 0.0, 5.0), Eigen::Vector3d(2.0, 10.0, 10.0))});
  const PortScene scene(world);
  EXPECT_GT(scene.staticTriangleCount(), 12U);

  const auto ground = scene.castRay(Eigen::Vector3d(3.0, 4.0, 10.0), kDown, 100.0);
  ASSERT_TRUE(ground.has_value());
  EXPECT_NEAR(ground->range, 10.0, 1e-4);
  EXPECT_EQ(ground->label.object_id, world.groundId());
  EXPECT_EQ(ground->label.kind, ObjectKind::kGround);
  EXPECT_NEAR(std::abs(ground->normal_map.z()), 1.0, 1e-6);

  const auto hit = scene.castRay(Eigen::Vector3d(0.0, 0.0, 2.0), Eigen::Vector3d::UnitX(), 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->range, 19.0, 1e-4);
  EXPECT_EQ(hit->label.object_id, wall);
  EXPECT_EQ(hit->label.kind, ObjectKind::kBuilding);
  EXPECT_NEAR(std::abs(hit->normal_map.x()), 1.0, 1e-6);

  EXPECT_FALSE(
      scene.castRay(Eigen::Vector3d(0.0, 0.0, 2.0), Eigen::Vector3d::UnitZ(), 100.0).has_value());
  EXPECT_FALSE(
      scene.castRay(Eigen::Vector3d(0.0, 0.0, 2.0), Eigen::Vector3d::UnitX(), 10.0).has_value());
}

TEST(PortScene, InstancesAppearMoveAndDisappear) {
  const World world = test::makeFlatWorld();
  PortScene scene(world);
  const VehicleBody body;
  const PrototypeId igv = scene.registerPrototype(igvShapes(body), ObjectKind::kIgv);
  const InstanceId other =
      scene.createInstance(igv, 5000, test::pose(0.0, 10.0, body.lidar_height));
  scene.commit();
  const Eigen::Vector3d above(0.0, 10.0, 20.0);
  auto hit = scene.castRay(above, kDown, 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->label.object_id, 5000U);
  EXPECT_EQ(hit->label.kind, ObjectKind::kIgv);
  EXPECT_NEAR(hit->range, 20.0 - body.height, 1e-4);
  EXPECT_EQ(scene.instanceObjectId(other), 5000U);

  scene.setPose(other, test::pose(30.0, 10.0, body.lidar_height));
  EXPECT_FALSE(scene.committed());
  EXPECT_THROW(scene.rtcScene(), std::logic_error);
  scene.commit();
  hit = scene.castRay(above, kDown, 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->label.object_id, world.groundId());
  hit = scene.castRay(Eigen::Vector3d(30.0, 10.0, 20.0), kDown, 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->label.object_id, 5000U);

  scene.setEnabled(other, false);
  scene.commit();
  hit = scene.castRay(Eigen::Vector3d(30.0, 10.0, 20.0), kDown, 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->label.object_id, world.groundId());
  scene.setEnabled(other, true);
  scene.commit();
  EXPECT_EQ(scene.castRay(Eigen::Vector3d(30.0, 10.0, 20.0), kDown, 100.0)->label.object_id, 5000U);
}

TEST(PortScene, InstanceNormalsAndShapesTurnWithThePose) {
  const World world = test::makeFlatWorld();
  PortScene scene(world);
  const VehicleBody body;
  const PrototypeId igv = scene.registerPrototype(igvShapes(body), ObjectKind::kIgv);
  // Turned by 90 degrees the 15 m body lies along y: a ray along +x meets its 3 m side at x = -1.5.
  scene.createInstance(igv, 7, test::pose(0.0, 0.0, body.lidar_height, M_PI / 2.0));
  scene.commit();
  const auto hit = scene.castRay(Eigen::Vector3d(-20.0, 6.0, 0.5), Eigen::Vector3d::UnitX(), 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->label.object_id, 7U);
  EXPECT_NEAR(hit->range, 20.0 - 1.5, 1e-3);
  EXPECT_NEAR(std::abs(hit->normal_map.x()), 1.0, 1e-5);
  // Unturned it would be 7.5 m away at y = 6 as well, but turned it ends at y = 7.5: a ray at y = 8
  // misses.
  EXPECT_FALSE(
      scene.castRay(Eigen::Vector3d(-20.0, 8.0, 0.5), Eigen::Vector3d::UnitX(), 100.0).has_value());
}

TEST(PortScene, ObjectIdsAreCheckedAndExcludedObjectsLeftOut) {
  World world = test::makeFlatWorld();
  const std::uint32_t crane = world.addObject(
      ObjectKind::kGantryCrane,
      placeShapes(gantryCraneShapes(GantryCraneSpec{}), Eigen::Vector3d(0, 0, 0), 0.0));
  const std::uint32_t post = world.addObject(
      ObjectKind::kLampPost, {cylinderShape(Eigen::Vector3d(40.0, 0.0, 12.5), 0.4, 25.0)});
  PortScene scene(world, SceneParams{}, {crane});
  // The excluded crane is gone: a ray down on its girder reaches the ground.
  const GantryCraneSpec spec;
  const auto down = scene.castRay(Eigen::Vector3d(0.5 * spec.wheelbase, 0.0, 40.0), kDown, 100.0);
  ASSERT_TRUE(down.has_value());
  EXPECT_EQ(down->label.object_id, world.groundId());
  const PrototypeId proto =
      scene.registerPrototype(gantryCraneShapes(spec), ObjectKind::kGantryCrane);
  EXPECT_NO_THROW(scene.createInstance(proto, crane, test::pose(0.0, 0.0, 0.0)));  // its id is free
  EXPECT_THROW(scene.createInstance(proto, post, test::pose(0.0, 0.0, 0.0)), std::invalid_argument);
  EXPECT_THROW(scene.createInstance(proto, crane, test::pose(0.0, 0.0, 0.0)),
               std::invalid_argument);
  EXPECT_THROW(scene.createInstance(proto, 0, test::pose(0.0, 0.0, 0.0)), std::invalid_argument);
  EXPECT_THROW(scene.createInstance(proto + 1, 9999, test::pose(0.0, 0.0, 0.0)),
               std::invalid_argument);
  EXPECT_THROW(scene.setPose(42, test::pose(0.0, 0.0, 0.0)), std::out_of_range);
  EXPECT_THROW(scene.registerPrototype({}, ObjectKind::kTruck), std::invalid_argument);
  scene.commit();
  const auto girder = scene.castRay(Eigen::Vector3d(0.5 * spec.wheelbase, 0.0, 40.0), kDown, 100.0);
  ASSERT_TRUE(girder.has_value());
  EXPECT_EQ(girder->label.object_id, crane);
  EXPECT_NEAR(girder->range, 40.0 - (spec.girder_height + 3.0), 1e-3);
}

TEST(PortScene, StandardPrototypesHaveTheirSizesAndFrames) {
  const World world = test::makeFlatWorld();
  PortScene scene(world);
  const VehicleBody body;
  const StandardPrototypes p = registerStandardPrototypes(scene, body, world.layout);
  // Each placed on the ground as its frame says, 40 m apart along x.
  scene.createInstance(p.igv, 101, test::pose(0.0, 0.0, body.lidar_height));
  scene.createInstance(p.truck, 102, test::pose(40.0, 0.0, 2.0));
  scene.createInstance(p.container_40ft, 103, test::pose(80.0, 0.0, 0.0));
  scene.createInstance(p.container_20ft, 104, test::pose(-40.0, 0.0, 0.0, M_PI / 2.0));
  scene.commit();
  const auto top = [&](double x, double y) {
    const auto hit = scene.castRay(Eigen::Vector3d(x, y, 60.0), kDown, 100.0);
    return hit.has_value() ? std::make_pair(hit->label.object_id, 60.0 - hit->range)
                           : std::make_pair(0U, -1.0);
  };
  EXPECT_EQ(top(7.4, 1.4).first, 101U);
  EXPECT_NEAR(top(7.4, 1.4).second, body.height, 1e-4);
  EXPECT_EQ(top(7.6, 0.0).first, world.groundId());  // 15 m long
  EXPECT_EQ(top(40.0 - 1.8, 0.0).first, 102U);
  EXPECT_NEAR(top(40.0 - 1.8, 0.0).second, 4.0, 1e-4);      // 4 m tall on its container
  EXPECT_EQ(top(40.0 + 8.2, 0.0).first, 102U);              // cab at the front
  EXPECT_EQ(top(40.0 + 8.4, 0.0).first, world.groundId());  // 16.5 m long
  EXPECT_NEAR(top(80.0 + 6.0, 1.1).second, 2.59, 1e-4);
  EXPECT_EQ(top(-40.0, 2.9).first, 104U);  // turned: 6.06 m along y
  EXPECT_EQ(top(-40.0, 3.1).first, world.groundId());
  // truckShapes() itself stands on the ground, 4 m tall.
  double bottom = 1e9;
  double top_z = -1e9;
  for (const Shape& shape : truckShapes()) {
    bottom = std::min(bottom, shape.centre.z() - 0.5 * shape.size.z());
    top_z = std::max(top_z, shape.centre.z() + 0.5 * shape.size.z());
  }
  EXPECT_NEAR(bottom, 0.0, 1e-12);
  EXPECT_NEAR(top_z, kTruckHeight, 1e-12);
}

TEST(PortScene, BadShapesAreRejected) {
  World world = test::makeFlatWorld();
  world.addObject(ObjectKind::kBuilding,
                  {boxShape(Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d(1.0, 0.0, 1.0))});
  EXPECT_THROW(PortScene{world}, std::invalid_argument);
}

}  // namespace
}  // namespace duloc::sim
