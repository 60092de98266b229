// MAP_STALE per tile: the prior map of a tile no longer matches the world. Evidence is each
// vehicle report's change_evidence for the tile, per sub-cell (10 m squares of the 50 m tile, so a
// moved container is a large share of its sub-cell rather than a few percent of the tile). A
// sub-cell report with at least cell_min_points points counts; it is stale evidence when at least
// cell_min_unexplained of them, and a share of at least share_raise, are unexplained by the prior
// map (neither a plane nor a map point in their voxel). The tile is raised once one of its
// sub-cells, within window_s, has stale evidence from min_vehicles vehicles, or from one vehicle
// in one_vehicle_reports reports spanning one_vehicle_span_s (a passing truck crosses a 10 m
// sub-cell in a second or two, a changed stack stays in view), and its stale reports are at least
// min_stale_ratio of its counted reports (what every vehicle keeps seeing, not one glimpse). It
// clears once no stale evidence came for clear_quiet_s while clear_reports well-sampled reports
// (tile share below share_clear) from min_vehicles vehicles explained the tile: vehicles that see
// only the unchanged part of a tile explain it too, so explaining reports alone must not clear it;
// or when the manifest raises the tile's version (the map was updated). A report without
// sub-cells counts as one sub-cell covering the tile.
#pragma once

#include <deque>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "duloc/monitor/alert_latch.hpp"
#include "duloc/monitor/reports.hpp"

namespace duloc::monitor {

struct MapStaleParams {
  std::uint64_t cell_min_points = 40;       ///< points a sub-cell report needs to count
  std::uint64_t cell_min_unexplained = 20;  ///< unexplained points of a stale sub-cell report
  double share_raise = 0.40;                ///< [0, 1] unexplained share of a stale sub-cell report
  double min_stale_ratio = 0.20;    ///< [0, 1] of a sub-cell's counted reports in the window
  int min_vehicles = 2;             ///< distinct vehicles with stale evidence that raise
  int one_vehicle_reports = 5;      ///< or stale reports of one vehicle ...
  double one_vehicle_span_s = 4.0;  ///< [s] ... from first to last at least this long
  double window_s = 600.0;          ///< [s] evidence older than this is forgotten
  std::uint64_t min_points = 200;   ///< tile points a report needs to explain the tile
  double share_clear = 0.10;        ///< [0, 1] tile share below: the report explains it
  int clear_reports = 3;            ///< explaining reports (from min_vehicles) that clear
  double clear_quiet_s = 300.0;     ///< [s] without stale evidence before it may clear
  double min_active_s = 10.0;       ///< [s]
};

void validate(const MapStaleParams& params);

/// Every report on a tile since the start (not windowed): what tuning the thresholds needs.
struct EvidenceTally {
  std::uint64_t reports = 0;        ///< with a sub-cell of at least cell_min_points points
  std::uint64_t stale_reports = 0;  ///< of those, with a stale sub-cell
  std::uint64_t thin_reports = 0;   ///< without
  double max_share = 0.0;           ///< [0, 1] largest unexplained share of a counted sub-cell
  double last_share = 0.0;          ///< [0, 1] the same in the last counted report
  std::set<std::string> vehicles;   ///< that sent counted reports
};

class TileStaleRule {
 public:
  explicit TileStaleRule(const MapStaleParams& params) : params_(params) {}

  RuleOutcome onEvidence(const std::string& vehicle_id, const TileEvidence& evidence,
                         StampNs now_ns);
  /// The tile's version rose in the manifest: evidence against the old version is dropped.
  RuleOutcome onNewVersion(StampNs now_ns);

  bool active() const { return active_; }
  /// Mean unexplained share of the stale sub-cell evidence in the window (0 without any).
  double staleShare() const;
  /// Distinct vehicles with stale evidence in the window.
  int vehiclesReporting() const;
  const EvidenceTally& tally() const { return tally_; }

 private:
  struct CellReport {
    std::string vehicle_id;
    StampNs at_ns = 0;
    double share = 0.0;
    bool stale = false;
  };
  using CellKey = std::pair<int, int>;
  void forget(StampNs now_ns);
  /// Whether the sub-cell's reports in the window raise the tile.
  bool enough(const std::deque<CellReport>& reports) const;
  /// Counts the report's sub-cells; returns the stale one that raises, if any, and whether any is
  /// stale.
  std::pair<bool, const std::deque<CellReport>*> count(const std::string& vehicle_id,
                                                       const TileEvidence& e, StampNs now_ns);
  RuleOutcome onExplaining(const std::string& vehicle_id, const TileEvidence& e, StampNs now_ns);

  MapStaleParams params_;
  std::map<CellKey, std::deque<CellReport>> cells_;
  int explained_in_row_ = 0;  ///< since the last stale evidence
  StampNs last_stale_ns_ = 0;
  std::set<std::string> explained_by_;  ///< vehicles of the explaining streak
  EvidenceTally tally_;
  bool active_ = false;
  StampNs raised_ns_ = 0;
};

}  // namespace duloc::monitor
