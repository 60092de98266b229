// Scores the fleet monitor's alerts against what really happened: the injected faults and each
// vehicle's true pose error (from the evaluator). Pure computation on sim-time series.
//
// - A fault is detected when its expected alert (imu-dropout, lidar-blackout: SENSOR_FAULT;
//   silent: OFFLINE) is raised on its vehicle inside [start, start + duration + grace]; the delay
//   is raise - start.
// - A drift event is a moment a vehicle's true error passes drift_error_m (re-armed once the error
//   stayed below rearm_error_m for rearm_s); it is detected when DRIFT is active on the vehicle at
//   some moment of [t, t + drift_deadline_s].
// - An alert is false when nothing explains it: no fault window of its vehicle around it, and for
//   DRIFT no true error of at least explained_error_m within +-explain_margin_s. Tile alerts
//   (MAP_STALE with a tile) are scored against the simulator's record elsewhere.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "duloc/replay/fault_plan.hpp"

namespace duloc::replay {

struct TimedAlert {
  std::string kind;       ///< "DRIFT", "MAP_STALE", "OFFLINE", "SENSOR_FAULT", "OUT_OF_MAP"
  std::string vehicle;    ///< "" for tile alerts
  std::string tile;       ///< "" for vehicle alerts
  double raised_s = 0.0;  ///< [s] sim time
  double cleared_s = std::numeric_limits<double>::infinity();  ///< [s] sim time; inf while active
  double value = 0.0;
  std::string message;
};

struct ErrorSeries {
  std::string vehicle;
  std::vector<double> t_s;      ///< [s] sim time, increasing
  std::vector<double> error_m;  ///< true translation error [m]
};

struct ScoringParams {
  double grace_s = 5.0;             ///< [s] after a fault's end its alert still counts
  double drift_error_m = 0.5;       ///< [m] true error that must raise DRIFT
  double drift_deadline_s = 2.0;    ///< [s] ... within this
  double rearm_error_m = 0.3;       ///< [m]
  double rearm_s = 5.0;             ///< [s]
  double explained_error_m = 0.25;  ///< [m] a DRIFT alert near such an error is not false
  double explain_margin_s = 3.0;    ///< [s]
  double end_margin_s =
      1.0;  ///< [s] alerts raised this close to the end (the fleet stopping) are not scored
};

struct FaultOutcome {
  Fault fault;
  std::string expected_kind;  ///< "" when no alert is expected (server-restart, drift: see events)
  bool detected = false;
  double delay_s = 0.0;  ///< [s] raise - fault start, when detected
};

struct DriftEvent {
  std::string vehicle;
  double t_s = 0.0;  ///< [s] the true error passed drift_error_m
  bool detected = false;
  double delay_s = 0.0;  ///< [s] 0 when DRIFT was already active
};

struct AlertScore {
  std::vector<FaultOutcome> faults;
  std::vector<DriftEvent> drift_events;
  std::vector<TimedAlert> false_alerts;
  std::vector<TimedAlert> explained_alerts;
};

/// `end_s`: the end of the drive [s]; vehicles go silent until then.
AlertScore scoreAlerts(const FaultPlan& plan, const std::vector<ErrorSeries>& errors,
                       const std::vector<TimedAlert>& alerts, double end_s,
                       const ScoringParams& params = {});

/// Moments the error passes params.drift_error_m (see the file comment), before `until_s`.
std::vector<double> driftCrossings(const ErrorSeries& series, double until_s,
                                   const ScoringParams& params);

}  // namespace duloc::replay
