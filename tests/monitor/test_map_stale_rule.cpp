// MAP_STALE: per-sub-cell evidence of several vehicles (or one vehicle that keeps seeing it)
// raises, a transient object does not, explained reports and a new tile version clear; per
// vehicle, an outdated tile version beyond the grace period raises.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "duloc/monitor/map_stale_rule.hpp"
#include "duloc/monitor/outdated_tile_rule.hpp"
#include "monitor_test_support.hpp"

namespace duloc::monitor {
namespace {

using testing::healthyHealth;
using testing::ManualClock;
using testing::tileAt;

/// A report without sub-cells: one sub-cell covering the tile.
TileEvidence evidence(std::uint64_t points, std::uint64_t unexplained) {
  return {"t_+0001_+0000", points, unexplained, 0.0, {}};
}

/// A report over the 25 sub-cells (10 m) of a 50 m tile: `points` in each, none unexplained but
/// in the sub-cells of `changed` (each with `changed_points`, `unexplained` of them unexplained).
TileEvidence subCells(std::uint64_t points, const std::vector<std::pair<int, int>>& changed,
                      std::uint64_t changed_points, std::uint64_t unexplained) {
  TileEvidence e{"t_+0001_+0000", 0, 0, 10.0, {}};
  for (int ix = 0; ix < 5; ++ix) {
    for (int iy = 0; iy < 5; ++iy) {
      const bool is_changed =
          std::find(changed.begin(), changed.end(), std::make_pair(ix, iy)) != changed.end();
      e.cells.push_back(
          {ix, iy, is_changed ? changed_points : points, is_changed ? unexplained : 0});
      e.points += e.cells.back().points;
      e.unexplained += e.cells.back().unexplained;
    }
  }
  return e;
}

class TileStaleRuleTest : public ::testing::Test {
 protected:
  ManualClock clock_;
  MapStaleParams params_;
  TileStaleRule rule_{params_};
};

TEST_F(TileStaleRuleTest, AChangedSubCellRaisesWhereTheTileShareIsSmall) {
  // One changed container: 70 of 100 points of sub-cell (2, 3) unexplained, 0.7 % of the tile.
  const TileEvidence e = subCells(400, {{2, 3}}, 100, 70);
  ASSERT_LT(static_cast<double>(e.unexplained) / static_cast<double>(e.points), 0.01);
  EXPECT_EQ(rule_.onEvidence("IGV01", e, clock_.advance(1.0)).event, LatchEvent::kNone);
  const auto out = rule_.onEvidence("IGV02", e, clock_.advance(1.0));
  EXPECT_EQ(out.event, LatchEvent::kRaised);
  EXPECT_EQ(out.tile_id, "t_+0001_+0000");
  EXPECT_NEAR(out.value, 0.7, 1e-9);
  EXPECT_EQ(rule_.vehiclesReporting(), 2);
  EXPECT_EQ(rule_.tally().stale_reports, 2u);
}

TEST_F(TileStaleRuleTest, OneVehicleRaisesOnceTheSubCellStaysStaleForSeconds) {
  const TileEvidence e = subCells(400, {{0, 4}}, 200, 150);
  for (int i = 0; i < 4; ++i) {  // four reports over 3 s: a glimpse
    EXPECT_EQ(rule_.onEvidence("IGV01", e, clock_.advance(1.0)).event, LatchEvent::kNone) << i;
  }
  EXPECT_EQ(rule_.onEvidence("IGV01", e, clock_.advance(1.0)).event, LatchEvent::kRaised);
}

TEST_F(TileStaleRuleTest, ATransientObjectDoesNotRaise) {
  // The sub-cells along the lane were seen explained many times before.
  for (int i = 0; i < 4; ++i) {
    for (const char* vehicle : {"IGV03", "IGV04"}) {
      EXPECT_EQ(rule_.onEvidence(vehicle, subCells(400, {}, 0, 0), clock_.advance(1.0)).event,
                LatchEvent::kNone);
    }
  }
  // A truck drives along row 2, two reports per sub-cell, and a second vehicle glimpses it at the
  // end.
  for (int ix = 0; ix < 5; ++ix) {
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(
          rule_.onEvidence("IGV01", subCells(400, {{ix, 2}}, 200, 150), clock_.advance(1.0)).event,
          LatchEvent::kNone)
          << ix;
    }
  }
  EXPECT_EQ(rule_.onEvidence("IGV02", subCells(400, {{4, 2}}, 200, 150), clock_.advance(1.0)).event,
            LatchEvent::kNone);  // 3 stale of 19 reports of sub-cell (4, 2): below 20 %
  EXPECT_FALSE(rule_.active());
  EXPECT_EQ(rule_.vehiclesReporting(), 2);
  // A thing that stays there is seen stale again: at 4 of 20 reports it raises.
  EXPECT_EQ(rule_.onEvidence("IGV02", subCells(400, {{4, 2}}, 200, 150), clock_.advance(1.0)).event,
            LatchEvent::kRaised);
}

TEST_F(TileStaleRuleTest, ThinOrExplainedReportsAreNoEvidence) {
  rule_.onEvidence("IGV01", evidence(30, 30), clock_.advance(1.0));     // too few points
  rule_.onEvidence("IGV02", evidence(1000, 100), clock_.advance(1.0));  // 10 %: explained
  rule_.onEvidence("IGV03", evidence(100, 500), clock_.advance(1.0));   // inconsistent counts
  rule_.onEvidence("IGV04", evidence(60, 15), clock_.advance(1.0));     // too few unexplained
  rule_.onEvidence("IGV05", subCells(400, {{1, 1}}, 30, 30), clock_.advance(1.0));  // thin sub-cell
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
