// MAP_STALE per tile: the prior map of a tile no longer matches the world. Evidence is each
// vehicle report's change_evidence for the tile: a report counts as stale evidence when it has
// at least min_points points of which a share of at least share_raise is unexplained by the prior
// map. The tile is raised once, within window_s, stale evidence came from min_vehicles vehicles,
// or from one vehicle on min_passes passes (reports at least pass_gap_s apart): one vehicle's
// single pass past a parked truck is not enough. It clears once no stale evidence came for
// clear_quiet_s while clear_reports well-sampled reports from min_vehicles vehicles explained the
// tile (share below share_clear): vehicles that see only the unchanged part of a 50 m tile
// explain it too, so explaining reports alone must not clear it (in a yard fleet run they
// cleared changed tiles within seconds); or when the manifest raises the tile's version (the map
// was updated).
#pragma once

#include <deque>
#include <map>
#include <set>
#include <string>

#include "duloc/monitor/alert_latch.hpp"
#include "duloc/monitor/reports.hpp"

namespace duloc::monitor {

struct MapStaleParams {
  std::uint64_t min_points = 200;  ///< points a report needs to count either way
  double share_raise = 0.30;       ///< [0, 1] unexplained share of stale evidence
  double share_clear = 0.10;       ///< [0, 1] below: the report explains the tile
  int min_vehicles = 2;            ///< distinct vehicles with stale evidence that raise
  int min_passes = 3;              ///< or passes of one vehicle
  double pass_gap_s = 30.0;        ///< [s] reports of one vehicle this far apart are two passes
  double window_s = 600.0;         ///< [s] evidence older than this is forgotten
  int clear_reports = 3;           ///< explaining reports (from min_vehicles) that clear
  double clear_quiet_s = 300.0;    ///< [s] without stale evidence before it may clear
  double min_active_s = 10.0;      ///< [s]
};

void validate(const MapStaleParams& params);

/// Every report on a tile since the start (not windowed): what tuning the thresholds needs.
struct EvidenceTally {
  std::uint64_t reports = 0;        ///< with at least min_points points
  std::uint64_t stale_reports = 0;  ///< of those, at or above share_raise
  std::uint64_t thin_reports = 0;   ///< below min_points
  double max_share = 0.0;           ///< [0, 1] of the well-sampled reports
  double last_share = 0.0;          ///< [0, 1]
  std::set<std::string> vehicles;   ///< that sent well-sampled reports
};

class TileStaleRule {
 public:
  explicit TileStaleRule(const MapStaleParams& params) : params_(params) {}

  RuleOutcome onEvidence(const std::string& vehicle_id, const TileEvidence& evidence,
                         StampNs now_ns);
  /// The tile's version rose in the manifest: evidence against the old version is dropped.
  RuleOutcome onNewVersion(StampNs now_ns);

  bool active() const { return active_; }
  /// Mean unexplained share of the stale evidence in the window (0 without any).
  double staleShare() const;
  /// Distinct vehicles with stale evidence in the window.
  int vehiclesReporting() const;
  const EvidenceTally& tally() const { return tally_; }

 private:
  struct Stale {
    std::string vehicle_id;
    StampNs at_ns = 0;
    double share = 0.0;
  };
  void forget(StampNs now_ns);
  bool enough() const;

  MapStaleParams params_;
  std::deque<Stale> stale_;
  int explained_in_row_ = 0;  ///< since the last stale evidence
  StampNs last_stale_ns_ = 0;
  std::set<std::string> explained_by_;  ///< vehicles of the explaining streak
  EvidenceTally tally_;
  bool active_ = false;
  StampNs raised_ns_ = 0;
};

}  // namespace duloc::monitor
