// The real port's features: open aprons (yard blocks left empty), ships at the quay that sail and
// arrive between days; with the features off the world is exactly the ideal one.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/sim/world/day_changes.hpp"
#include "duloc/sim/world/world_generator.hpp"
#include "duloc/sim/world/world_json.hpp"
#include "world_test_utils.hpp"

namespace duloc::sim {
namespace {

PortFeatures allFeatures() {
  PortFeatures features;
  features.open_areas = features.ships = true;
  return features;
}

TEST(PortFeatures, OffGivesTheIdealWorldExactly) {
  const test::TempDir dir("duloc_port_features_off");
  writeWorldJson(generateWorld(WorldPreset::kPort, 7), nullptr, dir.file("a.json"));
  writeWorldJson(generateWorld(WorldPreset::kPort, 7, PortFeatures{}), nullptr, dir.file("b.json"));
  EXPECT_EQ(test::readFile(dir.file("a.json")), test::readFile(dir.file("b.json")));
}

TEST(PortFeatures, OpenBlocksHoldNeitherStacksNorCranes) {
  const World ideal = generateWorld(WorldPreset::kPort, 7);
  const World world = generateWorld(WorldPreset::kPort, 7, allFeatures());
  const PortFeatures features;
  ASSERT_EQ(world.open_areas.size(),
            static_cast<std::size_t>(std::llround(features.open_block_share *
                                                  static_cast<double>(world.blocks.size()))));
  for (const OpenArea& area : world.open_areas) {
    for (const WorldObject& object : world.objects) {
      if (object.kind != ObjectKind::kContainerStack && object.kind != ObjectKind::kGantryCrane)
        continue;
      for (const Shape& shape : object.shapes) {
        EXPECT_FALSE(area.footprint.contains(shape.centre.head<2>()))
            << "object " << object.id << " in block " << area.block;
      }
    }
    for (const ContainerSlot& slot : world.slots) EXPECT_NE(slot.block, area.block);
  }
  EXPECT_EQ(world.slots.size() +
                world.open_areas.size() *
                    static_cast<std::size_t>(world.layout.container_rows * world.layout.bays),
            ideal.slots.size());
  for (std::size_t i = 0; i < world.slots.size(); ++i) EXPECT_EQ(world.slots[i].index, i);
  EXPECT_EQ(world.cranes.size() + world.open_areas.size(), ideal.cranes.size());
}

TEST(PortFeatures, ShipsMoorSeawardOfTheQuayAndOneBerthStaysEmpty) {
  const World world = generateWorld(WorldPreset::kPort, 7, allFeatures());
  ASSERT_GE(world.berths.size(), 2u);
  int empty = 0;
  for (const Berth& berth : world.berths) {
    if (berth.ship.object_id == 0) {
      ++empty;
      continue;
    }
    const WorldObject* ship = world.find(berth.ship.object_id);
    ASSERT_NE(ship, nullptr);
    EXPECT_EQ(ship->kind, ObjectKind::kShip);
    EXPECT_LT(berth.ship.footprint.max().y(), 0.0);
    EXPECT_GE(berth.ship.footprint.min().x(), berth.x_start);
    EXPECT_LE(berth.ship.footprint.max().x(), berth.x_end);
    EXPECT_GE(berth.ship.length, 150.0);
  }
  EXPECT_GE(empty, 1);
}

TEST(PortFeatures, ShipsSailAndArriveOnADriveDayAndAreRecorded) {
  const World survey = generateWorld(WorldPreset::kPort, 7, allFeatures());
  AgeingMix mix;
  mix.enabled = true;
  mix.ship_turnover = 1.0;  // every berth changes
  World day = survey;
  const DayChanges changes = applyDayChanges(day, 0.1, 3, mix);
  ASSERT_EQ(changes.ship_changes.size(), survey.berths.size());
  for (const ShipChange& change : changes.ship_changes) {
    const Berth& before = survey.berths[static_cast<std::size_t>(change.berth)];
    const Berth& after = day.berths[static_cast<std::size_t>(change.berth)];
    if (change.arrived) {
      EXPECT_EQ(before.ship.object_id, 0u);
      ASSERT_NE(day.find(change.object_id), nullptr);
      EXPECT_TRUE(day.find(change.object_id)->changed);
    } else {
      EXPECT_EQ(before.ship.object_id, change.object_id);
      EXPECT_EQ(after.ship.object_id, 0u);
      EXPECT_EQ(day.find(change.object_id), nullptr);
    }
  }
  const test::TempDir dir("duloc_port_features_ships");
  writeWorldJson(day, &changes, dir.file("day.json"));
  const std::string text = test::readFile(dir.file("day.json"));
  EXPECT_NE(text.find("\"sailed\""), std::string::npos);
  EXPECT_NE(text.find("\"arrived\""), std::string::npos);
}

}  // namespace
}  // namespace duloc::sim
