// World generation: preset sizes and contents, unique ids, determinism, lanes clear of
// obstacles, everything standing on the terrain, the regular lamp-post grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "duloc/sim/world/world_generator.hpp"
#include "duloc/sim/world/world_json.hpp"
#include "world_test_utils.hpp"

namespace duloc::sim {
namespace {

/// 2D distance from a point to the footprint of a shape (0 inside).
double footprintDistance(const Shape& shape, const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = Eigen::Rotation2Dd(-shape.yaw) * (p - shape.centre.head<2>());
  if (shape.type == ShapeType::kCylinder) return std::max(0.0, local.norm() - 0.5 * shape.size.x());
  const Eigen::Vector2d outside = (local.cwiseAbs() - 0.5 * shape.size.head<2>()).cwiseMax(0.0);
  return outside.norm();
}

/// Shapes a vehicle (up to a 4 m truck) could touch: low enough and not flush with the ground.
bool isObstacle(const World& world, const WorldObject& object, const Shape& shape) {
  if (object.kind == ObjectKind::kGround || object.kind == ObjectKind::kCraneRail) return false;
  const double bottom = shape.centre.z() - 0.5 * shape.size.z();
  return bottom < world.terrain.height(shape.centre.x(), shape.centre.y()) + 5.0;
}

/// Smallest distance from any lane centre line to any obstacle footprint [m].
double laneClearance(const World& world) {
  double clearance = 1e9;
  for (const auto& [a, b] : world.lanes.edges) {
    const Eigen::Vector2d p = world.lanes.nodes[static_cast<std::size_t>(a)];
    const Eigen::Vector2d q = world.lanes.nodes[static_cast<std::size_t>(b)];
    const int samples = static_cast<int>((q - p).norm() / 0.5) + 1;
    for (const WorldObject& object : world.objects) {
      for (const Shape& shape : object.shapes) {
        if (!isObstacle(world, object, shape)) continue;
        // Cheap reject: shapes far from the whole edge.
        const double reach = 0.5 * shape.size.head<2>().norm() + 0.5 * (q - p).norm() + 10.0;
        if ((shape.centre.head<2>() - 0.5 * (p + q)).norm() > reach) continue;
        for (int i = 0; i <= samples; ++i) {
          clearance =
              std::min(clearance,
                       footprintDistance(shape, p + (q - p) * (static_cast<double>(i) / samples)));
        }
      }
    }
  }
  return clearance;
}

/// The first obstacle a 15 m x 3 m vehicle (0.3 m margin) would touch while turning through 90
/// degrees on `radius` at any intersection, with up to 10 m of straight lane before and after; ""
/// if none.
std::string firstTurnCollision(const World& world, double radius) {
  const Eigen::Vector2d half(7.5 + 0.3, 1.5 + 0.3);
  const auto& nodes = world.lanes.nodes;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const Eigen::Vector2d node = nodes[n];
    std::vector<const Shape*> near;
    for (const WorldObject& object : world.objects) {
      for (const Shape& shape : object.shapes) {
        if (isObstacle(world, object, shape) && (shape.centre.head<2>() - node).norm() < 60.0)
          near.push_back(&shape);
      }
    }
    const std::vector<int> neighbours = world.lanes.neighbours(static_cast<int>(n));
    for (const int from : neighbours) {
      for (const int to : neighbours) {
        const Eigen::Vector2d u =
            (node - nodes[static_cast<std::size_t>(from)]).normalized();  // arriving
        const Eigen::Vector2d w =
            (nodes[static_cast<std::size_t>(to)] - node).normalized();  // leaving
        if (std::abs(u.dot(w)) > 1e-6) continue;                        // only the 90 degree turns
        const Eigen::Vector2d centre = node - u * radius + w * radius;
        // Straight parts on the lanes themselves: a dead-end lane gives a shorter run-up.
        const double run_in =
            std::min(10.0, (node - nodes[static_cast<std::size_t>(from)]).norm() - radius);
        const double run_out =
            std::min(10.0, (nodes[static_cast<std::size_t>(to)] - node).norm() - radius);
        std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> poses;  // position, heading
        for (double s = -run_in; s <= 0.0; s += 0.5) poses.emplace_back(node - u * (radius - s), u);
        for (double theta = 0.0; theta <= M_PI / 2.0; theta += 0.02) {
          poses.emplace_back(centre - w * radius * std::cos(theta) + u * radius * std::sin(theta),
                             u * std::cos(theta) + w * std::sin(theta));
        }
        for (double s = 0.0; s <= run_out; s += 0.5) poses.emplace_back(node + w * (radius + s), w);
        for (const auto& [p, heading] : poses) {
          const Eigen::Vector2d side(-heading.y(), heading.x());
          for (const Shape* shape : near) {
            if ((shape->centre.head<2>() - p).norm() > 0.5 * shape->size.head<2>().norm() + 8.5)
              continue;
            // The vehicle's outline, sampled every 0.25 m, and the shape's centre inside it.
            const Eigen::Vector2d local = shape->centre.head<2>() - p;
            bool touches =
                std::abs(local.dot(heading)) < half.x() && std::abs(local.dot(side)) < half.y();
            for (double a = -1.0; a <= 1.0 && !touches; a += 0.25 / half.x()) {
              for (const double b : {-1.0, 1.0}) {
                touches = touches ||
                          footprintDistance(
                              *shape, p + heading * a * half.x() + side * b * half.y()) <= 0.0 ||
                          footprintDistance(
                              *shape, p + heading * b * half.x() + side * a * half.y()) <= 0.0;
              }
            }
            if (touches) {
              return "turn at node " + std::to_string(n) + " (" + std::to_string(node.x()) + ", " +
                     std::to_string(node.y()) + ") hits a shape at (" +
                     std::to_string(shape->centre.x()) + ", " + std::to_string(shape->centre.y()) +
                     ")";
            }
          }
        }
      }
    }
  }
  return "";
}

std::map<ObjectKind, int> kindCounts(const World& world) {
  std::map<ObjectKind, int> counts;
  for (const WorldObject& object : world.objects) ++counts[object.kind];
  return counts;
}

TEST(WorldGeneration, YardPresetHasEveryPartOfAPort) {
  const World world = generateWorld(WorldPreset::kYard, 11);
  EXPECT_NEAR(world.bounds.sizes().x(), 300.0, 1e-9);
  EXPECT_NEAR(world.bounds.sizes().y(), 200.0, 1e-9);
  EXPECT_EQ(world.slots.size(), 2U * 2U * 6U * 8U);
  EXPECT_EQ(world.blocks.size(), 4U);
  const auto counts = kindCounts(world);
  EXPECT_EQ(counts.at(ObjectKind::kGround), 1);
  EXPECT_EQ(counts.at(ObjectKind::kQuayCrane), 2);
  EXPECT_EQ(counts.at(ObjectKind::kGantryCrane), 4);
  EXPECT_EQ(counts.at(ObjectKind::kCraneRail), 2);
  EXPECT_EQ(counts.at(ObjectKind::kFence), 3);
  EXPECT_EQ(counts.at(ObjectKind::kCurb), 4);
  for (const ObjectKind kind : {ObjectKind::kContainerStack, ObjectKind::kLampPost,
                                ObjectKind::kBuilding, ObjectKind::kBollard}) {
    EXPECT_GT(counts.count(kind) != 0U ? counts.at(kind) : 0, 0) << kindName(kind);
  }
  EXPECT_EQ(world.cranes.size(), 6U);
  EXPECT_GE(world.lanes.nodes.size(), 9U);
}

TEST(WorldGeneration, PortPresetMatchesThePaperSize) {
  const World world = generateWorld(WorldPreset::kPort, 11);
  EXPECT_NEAR(world.bounds.sizes().x(), 1540.0, 1e-9);
  EXPECT_NEAR(world.bounds.sizes().y(), 600.0, 1e-9);
  EXPECT_EQ(world.slots.size(), 7U * 10U * 6U * 14U);
  const auto counts = kindCounts(world);
  EXPECT_EQ(counts.at(ObjectKind::kQuayCrane), 10);
  EXPECT_EQ(counts.at(ObjectKind::kGantryCrane), 70);
  EXPECT_GT(counts.at(ObjectKind::kLampPost), 200);
  for (const WorldObject& object : world.objects) {
    for (const Shape& shape : object.shapes) {
      // Everything but the quay cranes' booms (over the water) lies inside the bounds.
      if (object.kind == ObjectKind::kQuayCrane) continue;
      ASSERT_TRUE(world.bounds.contains(shape.centre.head<2>()))
          << kindName(object.kind) << " " << object.id;
    }
  }
}

TEST(WorldGeneration, IdsAreUniqueSortedAndNonZero) {
  const World world = generateWorld(WorldPreset::kYard, 3);
  std::set<std::uint32_t> ids;
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const WorldObject& object = world.objects[i];
    EXPECT_NE(object.id, 0U);
    EXPECT_TRUE(ids.insert(object.id).second) << "duplicate id " << object.id;
    if (i > 0) {
      EXPECT_GT(object.id, world.objects[i - 1].id);
    }
    EXPECT_EQ(world.find(object.id), &object);
    EXPECT_EQ(object.is_static, isStaticKind(object.kind));
    EXPECT_FALSE(object.changed);
  }
  EXPECT_EQ(world.objects.front().kind, ObjectKind::kGround);
  EXPECT_EQ(world.groundId(), world.objects.front().id);
  EXPECT_GT(world.next_object_id, world.objects.back().id);
  EXPECT_EQ(world.find(world.next_object_id), nullptr);
}

TEST(WorldGeneration, SameSeedGivesTheSameWorldBytes) {
  const test::TempDir dir("duloc_world_gen_same");
  writeWorldJson(generateWorld(WorldPreset::kYard, 42), nullptr, dir.file("a.json"));
  writeWorldJson(generateWorld(WorldPreset::kYard, 42), nullptr, dir.file("b.json"));
  const std::string a = test::readFile(dir.file("a.json"));
  EXPECT_GT(a.size(), 10000U);
  EXPECT_EQ(a, test::readFile(dir.file("b.json")));
}

TEST(WorldGeneration, DifferentSeedsGiveDifferentWorlds) {
  const World a = generateWorld(WorldPreset::kYard, 1);
  const World b = generateWorld(WorldPreset::kYard, 2);
  int differing_slots = 0;
  for (std::size_t i = 0; i < a.slots.size(); ++i) {
    differing_slots +=
        (a.slots[i].tiers != b.slots[i].tiers || a.slots[i].container != b.slots[i].container) ? 1
                                                                                               : 0;
  }
  EXPECT_GT(differing_slots, static_cast<int>(a.slots.size() / 4));
  int moved_cranes = 0;
  for (std::size_t i = 0; i < a.cranes.size(); ++i)
    moved_cranes += std::abs(a.cranes[i].position - b.cranes[i].position) > 0.5 ? 1 : 0;
  EXPECT_GT(moved_cranes, 0);
  EXPECT_NE(a.terrain.height(100.0, 100.0), b.terrain.height(100.0, 100.0));
}

TEST(WorldGeneration, LanesKeepHalfALaneWidthClearOfObstacles) {
  for (const WorldPreset preset : {WorldPreset::kYard, WorldPreset::kPort}) {
    const World world = generateWorld(preset, 5);
    EXPECT_GE(world.lanes.lane_width, 8.0);
    EXPECT_GE(laneClearance(world), 0.5 * world.lanes.lane_width) << presetName(preset);
  }
}

TEST(WorldGeneration, VehiclesTurnAtEveryIntersectionOnA12MetreRadius) {
  for (const WorldPreset preset : {WorldPreset::kYard, WorldPreset::kPort}) {
    const World world = generateWorld(preset, 6);
    EXPECT_EQ(firstTurnCollision(world, 12.0), "") << presetName(preset);
  }
}

TEST(WorldGeneration, EverythingStandsOnTheTerrain) {
  const World world = generateWorld(WorldPreset::kYard, 8);
  for (const WorldObject& object : world.objects) {
    if (object.shapes.empty()) continue;
    double lowest_gap = 1e9;  // bottom of the lowest shape above the ground under it
    for (const Shape& shape : object.shapes) {
      const double bottom = shape.centre.z() - 0.5 * shape.size.z();
      lowest_gap =
          std::min(lowest_gap, bottom - world.terrain.height(shape.centre.x(), shape.centre.y()));
    }
    EXPECT_LE(lowest_gap, 0.001) << kindName(object.kind) << " " << object.id << " floats";
    EXPECT_GE(lowest_gap, -1.0) << kindName(object.kind) << " " << object.id << " is buried";
  }
}

TEST(WorldGeneration, ContainerStacksFillTheirSlots) {
  const World world = generateWorld(WorldPreset::kYard, 9);
  int occupied = 0;
  for (const ContainerSlot& slot : world.slots) {
    if (slot.object_id == 0) {
      EXPECT_EQ(slot.tiers, 0);
      continue;
    }
    ++occupied;
    const WorldObject* stack = world.find(slot.object_id);
    ASSERT_NE(stack, nullptr);
    EXPECT_EQ(stack->kind, ObjectKind::kContainerStack);
    ASSERT_EQ(static_cast<int>(stack->shapes.size()), slot.tiers);
    EXPECT_GE(slot.tiers, 1);
    EXPECT_LE(slot.tiers, 5);
    for (const Shape& box : stack->shapes) {
      EXPECT_TRUE(box.size.isApprox(containerSize(slot.container)));
      EXPECT_LT((box.centre.head<2>() - slot.centre).norm(), 0.1);
    }
    EXPECT_TRUE(world.blocks[static_cast<std::size_t>(slot.block)].footprint.contains(slot.centre));
  }
  // About 75 % occupancy; the exact share depends on the seed.
  EXPECT_GT(occupied, static_cast<int>(world.slots.size()) / 2);
  EXPECT_LT(occupied, static_cast<int>(world.slots.size()));
}

TEST(WorldGeneration, LampPostsStandOnARegularGrid) {
  const World world = generateWorld(WorldPreset::kYard, 4);
  const double spacing = world.layout.lamp_spacing;
  int posts = 0;
  for (const WorldObject& object : world.objects) {
    if (object.kind != ObjectKind::kLampPost) continue;
    ++posts;
    const auto pole = std::find_if(object.shapes.begin(), object.shapes.end(),
                                   [](const Shape& s) { return s.type == ShapeType::kCylinder; });
    ASSERT_NE(pole, object.shapes.end());
    EXPECT_LT(pole->size.x(), 0.6);
    EXPECT_GE(pole->size.z(), 20.0);
    EXPECT_LE(pole->size.z(), 30.0);
    // One coordinate sits on the global grid of `spacing` metres.
    const double fx = std::remainder(pole->centre.x(), spacing);
    const double fy = std::remainder(pole->centre.y(), spacing);
    EXPECT_TRUE(std::abs(fx) < 1e-6 || std::abs(fy) < 1e-6) << pole->centre.transpose();
  }
  EXPECT_GE(posts, 15);
}

TEST(WorldGeneration, LayoutThatDoesNotFitIsRejected) {
  WorldLayout layout = presetLayout(WorldPreset::kYard);
  layout.block_columns = 5;
  EXPECT_THROW(generateWorld(layout, WorldPreset::kCustom, 1), std::invalid_argument);
  layout = presetLayout(WorldPreset::kYard);
  layout.block_rows = 4;
  EXPECT_THROW(generateWorld(layout, WorldPreset::kCustom, 1), std::invalid_argument);
  EXPECT_THROW(parsePreset("harbour"), std::invalid_argument);
  EXPECT_EQ(parsePreset("port"), WorldPreset::kPort);
}

}  // namespace
}  // namespace duloc::sim
