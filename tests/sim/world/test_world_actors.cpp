// World actors: gantry cranes travel slowly inside their block, containers go up and down under
// the trolley, everything is deterministic, and the actors drive scene instances.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "duloc/sim/world/structure_shapes.hpp"
#include "duloc/sim/world/world_actors.hpp"
#include "duloc/sim/world/world_generator.hpp"

namespace duloc::sim {
namespace {

class YardActors : public ::testing::Test {
 protected:
  YardActors()
      : world_(generateWorld(WorldPreset::kYard, 14)),
        actors_(makeWorldActors(world_, params_, 3)) {}
  const ContainerBlock& blockOf(std::uint32_t crane_id) const {
    for (const ContainerBlock& block : world_.blocks) {
      if (block.gantry_crane_id == crane_id) return block;
    }
    throw std::logic_error("crane without a block");
  }
  World world_;
  ActorParams params_;
  WorldActors actors_;
};

TEST_F(YardActors, HalfTheGantryCranesWorkEachWithAContainer) {
  ASSERT_EQ(actors_.actors.size(), 4U);  // 2 of 4 cranes, and their containers
  std::set<std::uint32_t> ids;
  for (const WorldActor& actor : actors_.actors) {
    EXPECT_TRUE(ids.insert(actor.object_id).second);
    EXPECT_FALSE(actor.shapes_in_object.empty());
  }
  ASSERT_EQ(actors_.replaced_static_ids.size(), 2U);
  for (const std::uint32_t id : actors_.replaced_static_ids) {
    ASSERT_NE(world_.find(id), nullptr);
    EXPECT_EQ(world_.find(id)->kind, ObjectKind::kGantryCrane);
  }
  EXPECT_EQ(actors_.actors[1].kind, ObjectKind::kContainer);
  EXPECT_EQ(world_.find(actors_.actors[1].object_id), nullptr);  // a new id
  EXPECT_GT(actors_.next_free_id, *ids.rbegin());
  EXPECT_GE(actors_.next_free_id, world_.next_object_id);
}

TEST_F(YardActors, CranesTravelSlowlyWithinTheirBlock) {
  const double max_speed = M_PI / 2.0 * 2.0 * params_.travel_window / params_.travel_time_s;
  for (const WorldActor& actor : actors_.actors) {
    if (actor.kind != ObjectKind::kGantryCrane) continue;
    const Eigen::AlignedBox2d& footprint = blockOf(actor.object_id).footprint;
    double travelled = 0.0;
    Eigen::Vector3d previous = actor.T_map_object_at(0.0).translation();
    const double dt = 0.5;
    for (double t = dt; t < 600.0; t += dt) {
      const Eigen::Isometry3d T = actor.T_map_object_at(t);
      const Eigen::Vector3d p = T.translation();
      ASSERT_TRUE(footprint.contains(p.head<2>())) << "t " << t;
      ASSERT_NEAR(p.y(), footprint.center().y(), 1e-9);
      ASSERT_NEAR(p.z(), world_.terrain.height(p.x(), p.y()), 1e-9);
      ASSERT_LE((p - previous).head<2>().norm() / dt, max_speed + 1e-6) << "t " << t;
      travelled += (p - previous).head<2>().norm();
      previous = p;
    }
    EXPECT_GT(travelled, 20.0);  // it does work
  }
}

TEST_F(YardActors, ContainersRiseAndLowerUnderTheTrolley) {
  const double trolley_y = GantryCraneSpec{}.trolley_y;
  for (std::size_t i = 0; i + 1 < actors_.actors.size(); i += 2) {
    const WorldActor& crane = actors_.actors[i];
    const WorldActor& box = actors_.actors[i + 1];
    double lowest = 1e9;
    double highest = -1e9;
    for (double t = 0.0; t < 200.0; t += 0.25) {
      const Eigen::Vector3d c = crane.T_map_object_at(t).translation();
      const Eigen::Vector3d b = box.T_map_object_at(t).translation();
      ASSERT_NEAR(b.x(), c.x(), 1e-9);
      ASSERT_NEAR(b.y(), c.y() + trolley_y, 0.05);
      const double height = b.z() - c.z();
      lowest = std::min(lowest, height);
      highest = std::max(highest, height);
    }
    EXPECT_NEAR(lowest, params_.hoist_low, 0.05);
    EXPECT_NEAR(highest, params_.hoist_high, 1e-9);
  }
}

TEST_F(YardActors, DeterministicFromTheSeed) {
  const WorldActors again = makeWorldActors(world_, params_, 3);
  const WorldActors other = makeWorldActors(world_, params_, 4);
  ASSERT_EQ(again.actors.size(), actors_.actors.size());
  double differs = 0.0;
  for (std::size_t i = 0; i < actors_.actors.size(); ++i) {
    for (const double t : {0.0, 33.3, 250.0}) {
      EXPECT_TRUE(
          again.actors[i].T_map_object_at(t).isApprox(actors_.actors[i].T_map_object_at(t)));
    }
    if (other.actors[i].object_id == actors_.actors[i].object_id) {
      differs += (other.actors[i].T_map_object_at(250.0).translation() -
                  actors_.actors[i].T_map_object_at(250.0).translation())
                     .norm();
    }
  }
  EXPECT_GT(differs + (other.replaced_static_ids != actors_.replaced_static_ids ? 1.0 : 0.0), 0.1);
}

TEST_F(YardActors, ActorsDriveSceneInstances) {
  PortScene scene(world_, SceneParams{}, actors_.replaced_static_ids);
  const std::vector<AnimatedInstance> animated = addActorsToScene(scene, actors_);
  ASSERT_EQ(animated.size(), actors_.actors.size());
  const WorldActor& crane = actors_.actors[0];
  const double t = 30.0;  // mid-travel
  updateAnimatedInstances(scene, animated, t);
  scene.commit();
  // Straight down onto one of the crane's main girders (at x = +wheelbase / 2 in its frame).
  const Eigen::Isometry3d T = crane.T_map_object_at(t);
  const Eigen::Vector3d above = T * Eigen::Vector3d(0.5 * GantryCraneSpec{}.wheelbase, 0.0, 40.0);
  const auto hit = scene.castRay(above, -Eigen::Vector3d::UnitZ(), 100.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->label.object_id, crane.object_id);
  EXPECT_EQ(hit->label.kind, ObjectKind::kGantryCrane);

  ActorParams none;
  none.moving_crane_share = 0.0;
  EXPECT_TRUE(makeWorldActors(world_, none, 1).actors.empty());
  ActorParams bad;
  bad.hoist_low = 20.0;
  EXPECT_THROW(makeWorldActors(world_, bad, 1), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::sim
