// Routes on the lane graph: they follow lanes, never turn back, respect the corner limits, and
// start nodes for several vehicles are distinct.
#include <gtest/gtest.h>

#include <set>

#include "duloc/sim/motion/route.hpp"
#include "motion_test_scenes.hpp"

namespace duloc::sim {
namespace {

using testing::distanceToLanes;
using testing::gridGraph;

TEST(Route, FollowsLanesWithoutUTurns) {
  const LaneGraph graph = gridGraph(5, 4, 60.0);
  const MotionLimits limits;
  const RouteParams params;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Route route = planRoute(graph, limits, params, 3000.0, seed, 6);
    EXPECT_GE(route.path.length(), 3000.0);
    EXPECT_FALSE(route.dead_end);
    ASSERT_GE(route.nodes.size(), 3u);
    EXPECT_EQ(route.nodes.front(), 6);
    for (std::size_t i = 0; i + 1 < route.nodes.size(); ++i) {
      const auto next = graph.neighbours(route.nodes[i]);
      EXPECT_NE(std::find(next.begin(), next.end(), route.nodes[i + 1]), next.end())
          << "not a lane";
      if (i + 2 < route.nodes.size()) {
        EXPECT_NE(route.nodes[i], route.nodes[i + 2]) << "U-turn";
      }
    }
    double worst = 0.0;
    for (double s = 0.0; s <= route.path.length(); s += 0.5) {
      worst = std::max(worst, distanceToLanes(graph, route.path.at(s).position));
    }
    EXPECT_LT(worst, 0.5 * graph.lane_width - params.lane_margin + 1e-9) << "seed " << seed;
    EXPECT_GT(worst, 1.0) << "corners should cut the node corners";
  }
}

TEST(Route, EndsAtTheLastNodeAndStopsLieOnThePath) {
  const LaneGraph graph = gridGraph(4, 4, 50.0);
  RouteParams params;
  params.stop_probability = 0.5;
  const Route route = planRoute(graph, MotionLimits{}, params, 2000.0, 11, 0);
  const Eigen::Vector2d last = graph.nodes[static_cast<std::size_t>(route.nodes.back())];
  EXPECT_LT((route.path.end().position - last).norm(), 1e-6);
  ASSERT_FALSE(route.stops.empty());
  for (std::size_t i = 0; i < route.stops.size(); ++i) {
    EXPECT_GT(route.stops[i].s, 0.0);
    EXPECT_LE(route.stops[i].s, route.path.length());
    EXPECT_GE(route.stops[i].dwell_s, params.min_dwell_s);
    EXPECT_LE(route.stops[i].dwell_s, params.max_dwell_s);
    if (i > 0) {
      EXPECT_GT(route.stops[i].s, route.stops[i - 1].s);
    }
  }
}

TEST(Route, NarrowLanesForbidTurnsAndEndInADeadEnd) {
  // Lanes 4 m wide cannot take a 12 m radius corner; the only way on from a corner of an L is a
  // turn.
  LaneGraph graph;
  graph.lane_width = 4.0;
  graph.nodes = {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}};
  graph.edges = {{0, 1}, {1, 2}};
  std::vector<std::string> warnings;
  const Logger logger(
      [&](LogLevel level, std::string_view, std::string_view message) {
        if (level == LogLevel::kWarn) warnings.emplace_back(message);
      },
      "test");
  const Route route = planRoute(graph, MotionLimits{}, RouteParams{}, 1000.0, 1, 0, logger);
  // The turn is still taken (there is no other way on) but reported.
  EXPECT_EQ(route.nodes.size(), 3u);
  EXPECT_TRUE(route.dead_end);
  EXPECT_NEAR(route.path.length(), 200.0, 10.0);
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings.front().find("leaves the lane"), std::string::npos) << warnings.front();

  // With 8 m lanes the same corner fits and nothing is reported.
  graph.lane_width = 8.0;
  warnings.clear();
  planRoute(graph, MotionLimits{}, RouteParams{}, 150.0, 1, 0, logger);
  EXPECT_TRUE(warnings.empty());
}

TEST(Route, ShortLanesTakeSharperTransitionsAndNeverTrapTheDrive) {
  const LaneGraph graph = testing::ladderGraph();
  const MotionLimits limits;
  const RouteParams params;
  bool used_sharper = false;
  for (int start = 0; start < static_cast<int>(graph.nodes.size()); ++start) {
    const Route route =
        planRoute(graph, limits, params, 3000.0, static_cast<std::uint64_t>(start) + 40, start);
    EXPECT_FALSE(route.dead_end) << "start " << start;
    EXPECT_GE(route.path.length(), 3000.0);
    for (const PathPiece& piece : route.path.pieces()) {
      EXPECT_LE(std::abs(piece.sharpness), limits.max_curvature_rate + 1e-12);
      EXPECT_LE(std::abs(piece.curvature0), 1.0 / limits.min_turn_radius + 1e-12);
      if (std::abs(piece.sharpness) > 1.01 * limits.curvature_rate) used_sharper = true;
    }
    double worst = 0.0;
    for (double s = 0.0; s <= route.path.length(); s += 0.5) {
      worst = std::max(worst, distanceToLanes(graph, route.path.at(s).position));
    }
    EXPECT_LT(worst, 0.5 * graph.lane_width - params.lane_margin + 1e-9) << "start " << start;
  }
  EXPECT_TRUE(used_sharper) << "the 14 m connectors need sharper transitions";
}

TEST(Route, DeadEndStopsTheRoute) {
  LaneGraph graph;
  graph.nodes = {{0.0, 0.0}, {80.0, 0.0}};
  graph.edges = {{0, 1}};
  const Route route = planRoute(graph, MotionLimits{}, RouteParams{}, 1000.0, 1, 0);
  EXPECT_TRUE(route.dead_end);
  EXPECT_NEAR(route.path.length(), 80.0, 1e-9);
}

TEST(Route, BadInputsNameTheFault) {
  LaneGraph graph = gridGraph(2, 2, 50.0);
  EXPECT_THROW(planRoute(graph, MotionLimits{}, RouteParams{}, 100.0, 1, 7), std::invalid_argument);
  graph.edges.emplace_back(0, 9);
  try {
    planRoute(graph, MotionLimits{}, RouteParams{}, 100.0, 1, 0);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("edges[4]"), std::string::npos) << e.what();
  }
  MotionLimits limits;
  limits.max_speed = -1.0;
  try {
    planRoute(gridGraph(2, 2, 50.0), limits, RouteParams{}, 100.0, 1, 0);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_speed"), std::string::npos) << e.what();
  }
}

TEST(StartNodes, DistinctSeparatedAndNotExcluded) {
  const LaneGraph graph = gridGraph(6, 5, 40.0);
  const std::vector<int> excluded = {0, 7, 14};
  const std::vector<int> starts = chooseStartNodes(graph, 10, 5, excluded, 50.0);
  ASSERT_EQ(starts.size(), 10u);
  std::set<int> unique(starts.begin(), starts.end());
  EXPECT_EQ(unique.size(), starts.size());
  std::vector<int> all = excluded;
  all.insert(all.end(), starts.begin(), starts.end());
  for (int s : starts) EXPECT_EQ(std::find(excluded.begin(), excluded.end(), s), excluded.end());
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      const double d = (graph.nodes[static_cast<std::size_t>(all[i])] -
                        graph.nodes[static_cast<std::size_t>(all[j])])
                           .norm();
      EXPECT_GE(d, 50.0) << all[i] << " and " << all[j];
    }
  }
  EXPECT_NE(chooseStartNodes(graph, 10, 5, excluded, 50.0),
            chooseStartNodes(graph, 10, 6, excluded, 50.0));
  EXPECT_EQ(chooseStartNodes(graph, 10, 5, excluded, 50.0), starts);
}

TEST(StartNodes, CrowdedGraphStillDistinctAndTooManyThrows) {
  const LaneGraph graph = gridGraph(3, 3, 20.0);
  const std::vector<int> starts = chooseStartNodes(graph, 9, 1, {}, 100.0);
  EXPECT_EQ(std::set<int>(starts.begin(), starts.end()).size(), 9u);
  EXPECT_THROW(chooseStartNodes(graph, 10, 1), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::sim

namespace duloc::sim {
namespace {

std::size_t lanesDriven(const Route& route) {
  std::set<std::pair<int, int>> driven;
  for (std::size_t i = 0; i + 1 < route.nodes.size(); ++i) {
    driven.insert({std::min(route.nodes[i], route.nodes[i + 1]),
                   std::max(route.nodes[i], route.nodes[i + 1])});
  }
  return driven.size();
}

TEST(Route, CoveringDriveReachesEveryLaneSoonerThanARandomWalk) {
  const LaneGraph graph = gridGraph(5, 4, 60.0);
  const MotionLimits limits;
  RouteParams covering;
  covering.cover_lanes = true;
  double total_lane_length = 0.0;
  for (const auto& [a, b] : graph.edges) {
    total_lane_length +=
        (graph.nodes[static_cast<std::size_t>(a)] - graph.nodes[static_cast<std::size_t>(b)])
            .norm();
  }
  std::size_t random_total = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    // Twice the lane length is ample for a walk that prefers new lanes on a grid.
    const Route cover = planRoute(graph, limits, covering, 2.0 * total_lane_length, seed, 0);
    EXPECT_EQ(lanesDriven(cover), graph.edges.size()) << "seed " << seed;
    random_total +=
        lanesDriven(planRoute(graph, limits, RouteParams{}, 2.0 * total_lane_length, seed, 0));
  }
  EXPECT_LT(random_total, 5 * graph.edges.size())
      << "a random walk covered as much: the test shows nothing";
}

}  // namespace
}  // namespace duloc::sim
