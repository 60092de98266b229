// How the model settles the alerts it restored from its store at start (internal to the monitor
// core). A restored alert stays up, marked `restored`, until one of:
//  - its rule raises it again: the book confirms it (first raise time kept, mark dropped);
//  - OFFLINE of a vehicle: the vehicle reports again (cleared at once, as OFFLINE always is);
//  - another vehicle alert: its vehicle has reported for confirm_s without the rule raising it;
//  - a vehicle that never reports again: forget_s after the restart, as a silent vehicle is
//    forgotten;
//  - a tile alert (MAP_STALE of a tile): not raised again within tile_confirm_s of the restart.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "duloc/monitor/alert_book.hpp"

namespace duloc::monitor::detail {

/// A clear the model is to apply through its book.
struct RestoredClear {
  AlertKind kind = AlertKind::kDrift;
  std::string vehicle_id;
  std::string tile_id;
  RuleOutcome outcome;
};

struct RestoredAlertParams {
  double confirm_s = 60.0;        ///< [s] of reports from the vehicle
  double tile_confirm_s = 600.0;  ///< [s] after the restart
  double forget_s = 3600.0;       ///< [s] after the restart, for a vehicle that never reports
};

class RestoredAlerts {
 public:
  explicit RestoredAlerts(const RestoredAlertParams& params) : params_(params) {}

  /// Starts settling `alerts` (the book's restored ones) from `now_ns`.
  void restore(const std::vector<Alert>& alerts, StampNs now_ns);
  /// An accepted report of `vehicle_id`: its restored OFFLINE to clear now, and the confirmation
  /// clock of its other restored alerts started.
  std::vector<RestoredClear> onReport(const std::string& vehicle_id, StampNs now_ns);
  /// The restored alerts whose time is up (those `book` no longer holds as restored are dropped).
  std::vector<RestoredClear> tick(const AlertBook& book, StampNs now_ns);
  bool empty() const { return pending_.empty(); }

 private:
  struct Pending {
    Alert alert;
    StampNs deadline_ns = 0;
    bool subject_seen = false;
  };

  static RestoredClear clearOf(const Alert& alert, std::string message);

  RestoredAlertParams params_;
  std::map<std::string, Pending> pending_;  ///< by alert id
};

}  // namespace duloc::monitor::detail
