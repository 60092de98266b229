// Traffic actors: kinds and sizes, distinct start nodes away from the simulated vehicles, they
// drive, stay on the lanes and sit on the ground.
#include <gtest/gtest.h>

#include <set>

#include "duloc/sim/motion/traffic.hpp"
#include "motion_test_scenes.hpp"

namespace duloc::sim {
namespace {

TEST(Traffic, ActorsDriveOnLanesFromDistinctNodes) {
  const LaneGraph graph = testing::gridGraph(6, 5, 60.0);
  const Terrain terrain = testing::portTerrain();
  const std::vector<int> vehicles = {0, 13};
  const double duration = 240.0;
  const std::vector<TrafficActor> actors =
      planTraffic(graph, terrain, 8, duration, 99, TrafficParams{}, vehicles);
  ASSERT_EQ(actors.size(), 8u);
  std::set<int> starts;
  std::set<std::string> names;
  int trucks = 0;
  for (const TrafficActor& actor : actors) {
    starts.insert(actor.start_node);
    names.insert(actor.name);
    EXPECT_EQ(std::find(vehicles.begin(), vehicles.end(), actor.start_node), vehicles.end());
    const TrafficParams defaults;
    if (actor.kind == ActorKind::kTruck) {
      ++trucks;
      EXPECT_EQ(actor.size, defaults.truck_size);
      EXPECT_EQ(actor.name.rfind("truck", 0), 0u);
    } else {
      EXPECT_EQ(actor.size, defaults.igv_size);
      EXPECT_EQ(actor.name.rfind("igv", 0), 0u);
    }
    const Eigen::Vector2d start = graph.nodes[static_cast<std::size_t>(actor.start_node)];
    EXPECT_LT((actor.T_map_box(0.0).translation().head<2>() - start).norm(), 1e-9);
    double worst_lane = 0.0;
    double worst_height = 0.0;
    double travelled = 0.0;
    Eigen::Vector3d previous = actor.T_map_box(0.0).translation();
    for (double t = 0.0; t <= duration; t += 0.1) {
      const Eigen::Isometry3d T = actor.T_map_box(t);
      const Eigen::Vector3d p = T.translation();
      worst_lane = std::max(worst_lane, testing::distanceToLanes(graph, p.head<2>()));
      // The box's bottom face touches the ground below its centre (to the tilt's cosine).
      const Eigen::Vector3d bottom = p - 0.5 * actor.size.z() * T.rotation().col(2);
      worst_height =
          std::max(worst_height, std::abs(bottom.z() - terrain.height(bottom.x(), bottom.y())));
      travelled += (p - previous).norm();
      previous = p;
    }
    EXPECT_LT(worst_lane, 0.5 * graph.lane_width) << actor.name;
    EXPECT_LT(worst_height, 0.05) << actor.name;
    EXPECT_GT(travelled, 300.0) << actor.name << " should drive";
  }
  EXPECT_EQ(starts.size(), actors.size());
  EXPECT_EQ(names.size(), actors.size());
  EXPECT_GT(trucks, 0);
  EXPECT_LT(trucks, 8);
}

TEST(Traffic, DeterministicAndBounded) {
  const LaneGraph graph = testing::gridGraph(3, 3, 60.0);
  const Terrain terrain = testing::flatTerrain();
  const auto a = planTraffic(graph, terrain, 3, 30.0, 5);
  const auto b = planTraffic(graph, terrain, 3, 30.0, 5);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].start_node, b[i].start_node);
    EXPECT_TRUE(a[i].T_map_box(17.0).matrix() == b[i].T_map_box(17.0).matrix());
  }
  EXPECT_THROW(planTraffic(graph, terrain, 10, 30.0, 5), std::invalid_argument);
  TrafficParams bad;
  bad.truck_fraction = 1.5;
  EXPECT_THROW(planTraffic(graph, terrain, 1, 30.0, 5, bad), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::sim
