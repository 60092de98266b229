// MAP_STALE: per-tile evidence of several vehicles (or passes) raises, explained reports and a
// new tile version clear; per vehicle, an outdated tile version beyond the grace period raises.
#include <gtest/gtest.h>

#include "duloc/monitor/map_stale_rule.hpp"
#include "duloc/monitor/outdated_tile_rule.hpp"
#include "monitor_test_support.hpp"

namespace duloc::monitor {
namespace {

using testing::healthyHealth;
using testing::ManualClock;
using testing::tileAt;

TileEvidence evidence(std::uint64_t points, std::uint64_t unexplained) {
  return {"t_+0001_+0000", points, unexplained};
}

class TileStaleRuleTest : public ::testing::Test {
 protected:
  ManualClock clock_;
  MapStaleParams params_;
  TileStaleRule rule_{params_};
};

TEST_F(TileStaleRuleTest, OneVehicleOnePassDoesNotRaiseASecondVehicleDoes) {
  for (int i = 0; i < 5; ++i) {  // five reports of one pass, 1 s apart
    EXPECT_EQ(rule_.onEvidence("IGV01", evidence(1000, 600), clock_.advance(1.0)).event,
              LatchEvent::kNone);
  }
  const auto out = rule_.onEvidence("IGV02", evidence(800, 400), clock_.advance(1.0));
  EXPECT_EQ(out.event, LatchEvent::kRaised);
  EXPECT_EQ(out.tile_id, "t_+0001_+0000");
  EXPECT_NEAR(out.value, (5 * 0.6 + 0.5) / 6, 1e-9);
  EXPECT_EQ(rule_.vehiclesReporting(), 2);
}

TEST_F(TileStaleRuleTest, OneVehicleOnSeveralPassesRaises) {
  EXPECT_EQ(rule_.onEvidence("IGV01", evidence(1000, 500), clock_.now_ns).event, LatchEvent::kNone);
  EXPECT_EQ(rule_.onEvidence("IGV01", evidence(1000, 500), clock_.advance(40.0)).event,
            LatchEvent::kNone);
  EXPECT_EQ(rule_.onEvidence("IGV01", evidence(1000, 500), clock_.advance(40.0)).event,
            LatchEvent::kRaised);
}

TEST_F(TileStaleRuleTest, ThinOrExplainedReportsAreNoEvidence) {
  rule_.onEvidence("IGV01", evidence(50, 50), clock_.advance(1.0));     // too few points
  rule_.onEvidence("IGV02", evidence(1000, 100), clock_.advance(1.0));  // 10 %: explained
  rule_.onEvidence("IGV03", evidence(100, 500), clock_.advance(1.0));   // inconsistent counts
  EXPECT_FALSE(rule_.active());
  EXPECT_EQ(rule_.vehiclesReporting(), 0);
}

TEST_F(TileStaleRuleTest, EvidenceOlderThanTheWindowIsForgotten) {
  rule_.onEvidence("IGV01", evidence(1000, 600), clock_.now_ns);
  const auto late = rule_.onEvidence("IGV02", evidence(1000, 600), clock_.advance(700.0));
  EXPECT_EQ(late.event, LatchEvent::kNone);
}

TEST_F(TileStaleRuleTest, ClearsAfterAQuietSpellOfExplainedReportsOrANewVersion) {
  rule_.onEvidence("IGV01", evidence(1000, 600), clock_.now_ns);
  ASSERT_EQ(rule_.onEvidence("IGV02", evidence(1000, 600), clock_.advance(1.0)).event,
            LatchEvent::kRaised);
  // Vehicles that see the unchanged part explain the tile, but stale evidence keeps coming.
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(rule_.onEvidence("IGV03", evidence(1000, 20), clock_.advance(10.0)).event,
              LatchEvent::kNone);
    EXPECT_EQ(rule_.onEvidence("IGV04", evidence(1000, 20), clock_.advance(10.0)).event,
              LatchEvent::kNone);
    rule_.onEvidence("IGV01", evidence(1000, 600), clock_.advance(10.0));
  }
  EXPECT_TRUE(rule_.active());
  clock_.advance(300.0);  // then no stale evidence for 5 min
  EXPECT_EQ(rule_.onEvidence("IGV03", evidence(1000, 20), clock_.advance(1.0)).event,
            LatchEvent::kNone);
  EXPECT_EQ(rule_.onEvidence("IGV03", evidence(1000, 200), clock_.advance(1.0)).event,
            LatchEvent::kNone);  // 20 %: in the band, the count goes on
  EXPECT_EQ(rule_.onEvidence("IGV03", evidence(1000, 20), clock_.advance(1.0)).event,
            LatchEvent::kNone);
  EXPECT_EQ(rule_.onEvidence("IGV03", evidence(1000, 20), clock_.advance(1.0)).event,
            LatchEvent::kNone);  // three in a row, but all from one vehicle
  EXPECT_EQ(rule_.onEvidence("IGV04", evidence(1000, 20), clock_.advance(1.0)).event,
            LatchEvent::kCleared);
  EXPECT_EQ(rule_.tally().reports, 67u);
  EXPECT_EQ(rule_.tally().stale_reports, 22u);
  EXPECT_EQ(rule_.tally().vehicles.size(), 4u);
  EXPECT_DOUBLE_EQ(rule_.tally().max_share, 0.6);

  rule_.onEvidence("IGV01", evidence(1000, 600), clock_.advance(1.0));
  ASSERT_EQ(rule_.onEvidence("IGV02", evidence(1000, 600), clock_.advance(1.0)).event,
            LatchEvent::kRaised);
  EXPECT_EQ(rule_.onNewVersion(clock_.advance(1.0)).event, LatchEvent::kCleared);
  EXPECT_EQ(rule_.vehiclesReporting(), 0);
}

TEST(OutdatedTileRule, AnOldVersionInUseBeyondTheGraceRaisesAndTheUpdateClears) {
  ManualClock clock;
  OutdatedTileRule rule{OutdatedTileParams{5.0}};
  MapTiles manifest;
  manifest.tiles = {tileAt(0, 0, 50.0, 2), tileAt(1, 0, 50.0, 1)};
  auto h = healthyHealth("IGV07", 0);
  h.tiles_in_use = {{"t_+0000_+0000", 1}, {"t_+0001_+0000", 1}};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(rule.onHealth(h, manifest, clock.advance(1.0)).event, LatchEvent::kNone) << i;
  }
  const auto out = rule.onHealth(h, manifest, clock.advance(1.0));
  EXPECT_EQ(out.event, LatchEvent::kRaised);
  EXPECT_EQ(out.tile_id, "t_+0000_+0000");
  h.tiles_in_use[0].version = 2;
  EXPECT_EQ(rule.onHealth(h, manifest, clock.advance(1.0)).event, LatchEvent::kCleared);
}

TEST(OutdatedTileRule, NoManifestNoAlert) {
  ManualClock clock;
  OutdatedTileRule rule{OutdatedTileParams{0.0}};
  auto h = healthyHealth("IGV07", 0);
  h.tiles_in_use = {{"t_+0000_+0000", 1}};
  EXPECT_EQ(rule.onHealth(h, MapTiles{}, clock.advance(1.0)).event, LatchEvent::kNone);
}

}  // namespace
}  // namespace duloc::monitor
