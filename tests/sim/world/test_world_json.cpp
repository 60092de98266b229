// world.json: every field the readers rely on, read back with nlohmann::json.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "duloc/sim/world/day_changes.hpp"
#include "duloc/sim/world/world_generator.hpp"
#include "duloc/sim/world/world_json.hpp"
#include "world_test_utils.hpp"

namespace duloc::sim {
namespace {

nlohmann::json load(const std::string& path) { return nlohmann::json::parse(test::readFile(path)); }

TEST(WorldJson, DescribesTheWholeWorld) {
  const World world = generateWorld(WorldPreset::kYard, 12);
  const test::TempDir dir("duloc_world_json_whole");
  writeWorldJson(world, nullptr, dir.file("world.json"));
  const nlohmann::json j = load(dir.file("world.json"));
  EXPECT_EQ(j.at("preset"), "yard");
  EXPECT_EQ(j.at("seed"), 12U);
  EXPECT_EQ(j.at("frame"), "map");
  EXPECT_DOUBLE_EQ(j.at("bounds_m").at("max").at(0).get<double>(), 300.0);
  EXPECT_DOUBLE_EQ(j.at("terrain").at("grade_y").get<double>(), world.terrain_params.grade_y);
  EXPECT_EQ(j.at("terrain").at("seed").get<std::uint64_t>(), world.terrain_seed);
  EXPECT_EQ(j.at("lanes").at("nodes_m").size(), world.lanes.nodes.size());
  EXPECT_EQ(j.at("lanes").at("edges").size(), world.lanes.edges.size());
  EXPECT_EQ(j.at("slots").size(), world.slots.size());
  EXPECT_EQ(j.at("cranes").size(), world.cranes.size());
  EXPECT_TRUE(j.at("changes").is_null());
  ASSERT_EQ(j.at("objects").size(), world.objects.size());
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const WorldObject& object = world.objects[i];
    const nlohmann::json& o = j.at("objects").at(i);
    EXPECT_EQ(o.at("id").get<std::uint32_t>(), object.id);
    EXPECT_EQ(parseKind(o.at("kind").get<std::string>()), object.kind);
    EXPECT_EQ(o.at("static").get<bool>(), object.is_static);
    EXPECT_EQ(o.at("changed").get<bool>(), false);
    ASSERT_EQ(o.at("shapes").size(), object.shapes.size());
    if (!object.shapes.empty()) {
      const nlohmann::json& s = o.at("shapes").at(0);
      EXPECT_NEAR(s.at("centre_m").at(2).get<double>(), object.shapes[0].centre.z(), 1e-4);
      EXPECT_NEAR(s.at("size_m").at(0).get<double>(), object.shapes[0].size.x(), 1e-4);
      EXPECT_NEAR(s.at("yaw_rad").get<double>(), object.shapes[0].yaw, 1e-4);
    }
  }
  EXPECT_EQ(j.at("objects").at(0).at("kind"), "ground");
}

TEST(WorldJson, RecordsTheDayChanges) {
  World world = generateWorld(WorldPreset::kYard, 13);
  const DayChanges changes = applyDayChanges(world, 0.25, 4);
  const test::TempDir dir("duloc_world_json_changes");
  writeWorldJson(world, &changes, dir.file("world.json"));
  const nlohmann::json j = load(dir.file("world.json"));
  const nlohmann::json& c = j.at("changes");
  EXPECT_EQ(c.at("changed_slot_count").get<std::size_t>(), changes.slot_changes.size());
  EXPECT_EQ(c.at("slots").size(), changes.slot_changes.size());
  EXPECT_EQ(c.at("changed_ids").get<std::vector<std::uint32_t>>(), changes.changed_ids);
  EXPECT_EQ(c.at("removed_ids").get<std::vector<std::uint32_t>>(), changes.removed_ids);
  int flagged = 0;
  for (const nlohmann::json& o : j.at("objects")) flagged += o.at("changed").get<bool>() ? 1 : 0;
  EXPECT_EQ(flagged, static_cast<int>(changes.changed_ids.size()));
  const std::string first = c.at("slots").at(0).at("change").get<std::string>();
  EXPECT_TRUE(first == "added" || first == "removed" || first == "moved_out") << first;
}

TEST(WorldJson, UnwritablePathThrowsNamingIt) {
  const World world = generateWorld(WorldPreset::kYard, 1);
  try {
    writeWorldJson(world, nullptr, "/nonexistent_dir_duloc/world.json");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_duloc/world.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace duloc::sim
