// Day changes: the exact number of slots changes, static structure stays, cranes move along
// their rails, the world stays consistent, and the same day seed gives the same day.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "duloc/sim/world/day_changes.hpp"
#include "duloc/sim/world/world_generator.hpp"
#include "duloc/sim/world/world_json.hpp"
#include "world_test_utils.hpp"

namespace duloc::sim {
namespace {

bool sameShapes(const std::vector<Shape>& a, const std::vector<Shape>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].type != b[i].type || a[i].centre != b[i].centre || a[i].size != b[i].size ||
        a[i].yaw != b[i].yaw)
      return false;
  }
  return true;
}

int differingSlots(const World& before, const World& after) {
  int count = 0;
  for (std::size_t i = 0; i < before.slots.size(); ++i) {
    const ContainerSlot& a = before.slots[i];
    const ContainerSlot& b = after.slots[i];
    count +=
        (a.object_id != b.object_id || a.tiers != b.tiers || a.container != b.container) ? 1 : 0;
  }
  return count;
}

TEST(DayChanges, ChangesExactlyTheRequestedShareOfSlots) {
  const World survey = generateWorld(WorldPreset::kYard, 21);
  const auto slots = static_cast<double>(survey.slots.size());
  for (const double fraction : {0.0, 0.013, 0.1, 0.25, 0.37, 0.8, 1.0}) {
    World day = survey;
    const DayChanges changes = applyDayChanges(day, fraction, 77);
    const auto expected = static_cast<std::size_t>(std::llround(fraction * slots));
    EXPECT_EQ(changes.slot_changes.size(), expected) << "fraction " << fraction;
    std::set<std::uint32_t> distinct;
    for (const SlotChange& change : changes.slot_changes) distinct.insert(change.slot);
    EXPECT_EQ(distinct.size(), expected) << "a slot changed twice at fraction " << fraction;
    EXPECT_EQ(differingSlots(survey, day), static_cast<int>(expected)) << "fraction " << fraction;
  }
}

TEST(DayChanges, StaticStructureIsUntouched) {
  const World survey = generateWorld(WorldPreset::kYard, 22);
  World day = survey;
  applyDayChanges(day, 0.3, 5);
  int static_objects = 0;
  for (const WorldObject& object : survey.objects) {
    if (!object.is_static) continue;
    ++static_objects;
    const WorldObject* same = day.find(object.id);
    ASSERT_NE(same, nullptr) << kindName(object.kind) << " " << object.id << " vanished";
    EXPECT_EQ(same->kind, object.kind);
    EXPECT_FALSE(same->changed);
    EXPECT_TRUE(sameShapes(same->shapes, object.shapes))
        << kindName(object.kind) << " " << object.id;
  }
  int static_after = 0;
  for (const WorldObject& object : day.objects) static_after += object.is_static ? 1 : 0;
  EXPECT_EQ(static_after, static_objects);
  EXPECT_EQ(day.lanes.nodes, survey.lanes.nodes);
  EXPECT_EQ(day.lanes.edges, survey.lanes.edges);
  EXPECT_EQ(day.terrain.height(123.0, 45.0), survey.terrain.height(123.0, 45.0));
}

TEST(DayChanges, CranesStandElsewhereOnTheirRails) {
  const World survey = generateWorld(WorldPreset::kYard, 23);
  World day = survey;
  const DayChanges changes = applyDayChanges(day, 0.0, 9);
  ASSERT_EQ(day.cranes.size(), survey.cranes.size());
  for (std::size_t i = 0; i < day.cranes.size(); ++i) {
    const CraneTrack& before = survey.cranes[i];
    const CraneTrack& after = day.cranes[i];
    EXPECT_EQ(after.object_id, before.object_id);
    EXPECT_GE(std::abs(after.position - before.position), 5.0) << "crane " << after.object_id;
    EXPECT_GE(after.position, 0.0);
    EXPECT_LE(after.position, after.length());
    const WorldObject* crane = day.find(after.object_id);
    ASSERT_NE(crane, nullptr);
    EXPECT_TRUE(crane->changed);
    EXPECT_FALSE(sameShapes(crane->shapes, survey.find(before.object_id)->shapes));
  }
  // Quay cranes keep their spacing on the shared rail.
  for (const CraneTrack& a : day.cranes) {
    for (const CraneTrack& b : day.cranes) {
      if (&a == &b || a.kind != ObjectKind::kQuayCrane || b.kind != ObjectKind::kQuayCrane)
        continue;
      EXPECT_GE(std::abs(a.position - b.position), day.layout.quay_crane_min_spacing);
    }
  }
  EXPECT_EQ(changes.moved_ids.size(), day.cranes.size());
}

TEST(DayChanges, WorldStaysConsistentAndChangesAreRecorded) {
  const World survey = generateWorld(WorldPreset::kYard, 24);
  World day = survey;
  const DayChanges changes = applyDayChanges(day, 0.4, 31);
  std::map<std::uint32_t, int> slots_of_stack;
  for (const ContainerSlot& slot : day.slots) {
    if (slot.object_id == 0) continue;
    ++slots_of_stack[slot.object_id];
    const WorldObject* stack = day.find(slot.object_id);
    ASSERT_NE(stack, nullptr);
    EXPECT_EQ(stack->kind, ObjectKind::kContainerStack);
    EXPECT_EQ(static_cast<int>(stack->shapes.size()), slot.tiers);
  }
  for (const WorldObject& object : day.objects) {
    if (object.kind == ObjectKind::kContainerStack) {
      EXPECT_EQ(slots_of_stack[object.id], 1) << "stack " << object.id;
    }
  }
  for (const std::uint32_t id : changes.removed_ids) EXPECT_EQ(day.find(id), nullptr);
  for (const std::uint32_t id : changes.added_ids) {
    ASSERT_NE(day.find(id), nullptr);
    EXPECT_EQ(survey.find(id), nullptr);
    EXPECT_TRUE(day.find(id)->changed);
  }
  std::vector<std::uint32_t> flagged;
  for (const WorldObject& object : day.objects) {
    if (object.changed) flagged.push_back(object.id);
  }
  EXPECT_EQ(flagged, changes.changed_ids);
  EXPECT_FALSE(changes.added_ids.empty());
  EXPECT_FALSE(changes.removed_ids.empty());
  // Moves change two slots each, and some happened at this fraction.
  int moved_out = 0;
  int moved_in = 0;
  for (const SlotChange& change : changes.slot_changes) {
    moved_out += change.type == SlotChangeType::kMovedOut ? 1 : 0;
    moved_in += change.type == SlotChangeType::kMovedIn ? 1 : 0;
  }
  EXPECT_GT(moved_out, 0);
  EXPECT_EQ(moved_out, moved_in);
}

TEST(DayChanges, SameDaySeedGivesTheSameDay) {
  const World survey = generateWorld(WorldPreset::kYard, 25);
  const test::TempDir dir("duloc_day_changes_seed");
  World a = survey;
  World b = survey;
  World c = survey;
  const DayChanges ca = applyDayChanges(a, 0.2, 100);
  const DayChanges cb = applyDayChanges(b, 0.2, 100);
  const DayChanges cc = applyDayChanges(c, 0.2, 101);
  writeWorldJson(a, &ca, dir.file("a.json"));
  writeWorldJson(b, &cb, dir.file("b.json"));
  writeWorldJson(c, &cc, dir.file("c.json"));
  EXPECT_EQ(test::readFile(dir.file("a.json")), test::readFile(dir.file("b.json")));
  EXPECT_NE(test::readFile(dir.file("a.json")), test::readFile(dir.file("c.json")));
}

TEST(DayChanges, FlagsResetOnTheNextDayAndBadFractionsThrow) {
  World day = generateWorld(WorldPreset::kYard, 26);
  applyDayChanges(day, 0.5, 1);
  const DayChanges second = applyDayChanges(day, 0.0, 2);
  EXPECT_TRUE(second.slot_changes.empty());
  EXPECT_EQ(second.changed_ids.size(), day.cranes.size());  // only the cranes moved again
  EXPECT_THROW(applyDayChanges(day, -0.1, 1), std::invalid_argument);
  EXPECT_THROW(applyDayChanges(day, 1.5, 1), std::invalid_argument);
  EXPECT_THROW(applyDayChanges(day, std::nan(""), 1), std::invalid_argument);
}

// The port's ageing mix: of the round(F x slots) changed slots, round(tier_share x count) get a
// tier more or less and round(shift_share x count) are shifted by decimetres; the rest are whole
// stacks added, removed or moved. F keeps its meaning (the share of slots affected).
TEST(DayChanges, PortAgeingMixesKindsInTheConfiguredShares) {
  const World survey = generateWorld(WorldPreset::kPort, 4);
  AgeingMix mix;
  mix.enabled = true;
  for (const double fraction : {0.05, 0.2, 0.5}) {
    World day = survey;
    const DayChanges changes = applyDayChanges(day, fraction, 13, mix);
    const auto count =
        static_cast<std::size_t>(std::llround(fraction * static_cast<double>(survey.slots.size())));
    std::map<std::string, std::size_t> kinds;
    std::set<std::uint32_t> distinct;
    for (const SlotChange& change : changes.slot_changes) {
      ++kinds[std::string(slotChangeKind(change.type))];
      distinct.insert(change.slot);
      const ContainerSlot& before = survey.slots[change.slot];
      const ContainerSlot& after = day.slots[change.slot];
      EXPECT_EQ(change.tiers_before, before.tiers);
      if (change.type == SlotChangeType::kTierAdded) {
        EXPECT_EQ(after.tiers, before.tiers + 1);
      }
      if (change.type == SlotChangeType::kTierRemoved) {
        EXPECT_EQ(after.tiers, before.tiers - 1);
      }
      if (change.type == SlotChangeType::kShifted) {
        const Eigen::Vector2d along(std::cos(before.yaw), std::sin(before.yaw));
        const Eigen::Vector2d across(-along.y(), along.x());
        EXPECT_GE(change.shift.norm(), mix.min_shift_m - 1e-12);
        EXPECT_LE(change.shift.norm(), mix.max_shift_m + 1e-12);
        EXPECT_LE(std::abs(change.shift.dot(across)), mix.max_across_m + 1e-12);
        const WorldObject* stack = day.find(after.object_id);
        ASSERT_NE(stack, nullptr);
        const Eigen::Vector2d moved =
            stack->shapes.front().centre.head<2>() -
            survey.find(before.object_id)->shapes.front().centre.head<2>();
        EXPECT_LT((moved - change.shift).norm(), 1e-9);
        EXPECT_EQ(after.tiers, before.tiers);
      }
    }
    EXPECT_EQ(changes.slot_changes.size(), count) << fraction;
    EXPECT_EQ(distinct.size(), count) << fraction;
    EXPECT_EQ(kinds["tier"],
              static_cast<std::size_t>(std::llround(mix.tier_share * static_cast<double>(count))));
    EXPECT_EQ(kinds["shift"],
              static_cast<std::size_t>(std::llround(mix.shift_share * static_cast<double>(count))));
    EXPECT_EQ(kinds["stack"], count - kinds["tier"] - kinds["shift"]);
  }
}

TEST(DayChanges, AgeingMixOffIsTheWholeStackDayOfBefore) {
  const World survey = generateWorld(WorldPreset::kYard, 21);
  const test::TempDir dir("duloc_day_changes_mix_off");
  World a = survey;
  World b = survey;
  const DayChanges plain = applyDayChanges(a, 0.3, 8);
  const DayChanges with_off = applyDayChanges(b, 0.3, 8, AgeingMix{});
  writeWorldJson(a, &plain, dir.file("a.json"));
  writeWorldJson(b, &with_off, dir.file("b.json"));
  EXPECT_EQ(test::readFile(dir.file("a.json")), test::readFile(dir.file("b.json")));
  for (const SlotChange& change : plain.slot_changes)
    EXPECT_EQ(slotChangeKind(change.type), "stack");
}

}  // namespace
}  // namespace duloc::sim
