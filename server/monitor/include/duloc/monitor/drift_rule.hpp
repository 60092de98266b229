// DRIFT: the vehicle's pose can no longer be trusted. Signals, strongest first:
//   - the agent's independent prior-map alignment check (map_check_offset_m / _yaw_rad), trusted
//     only when that check found enough inliers;
//   - state LOST;
//   - pose jumps: between consecutive 20 Hz pose samples, an implied speed beyond a vehicle's, or
//     a step away from the constant-velocity prediction beyond what its acceleration allows (raises
//     at once; not while INITIALIZING, when the start pose is refined on the map); the agent's
//     own max_pose_jump_m;
//   - weak, only together: prior-map inlier ratio low AND (residual RMS or position sigma high).
// Health arrives at 1 Hz, so the default hold (0.5 s) means two bad reports in a row; an offset
// beyond offset_immediate_m raises on one report. Why these values: server/monitor/README.md.
#pragma once

#include <optional>

#include "duloc/monitor/latched_rule.hpp"
#include "duloc/monitor/reports.hpp"

namespace duloc::monitor {

struct DriftParams {
  double offset_raise_m = 0.35;      ///< [m] map-check offset that raises (held)
  double offset_clear_m = 0.20;      ///< [m] below this it may clear
  double offset_immediate_m = 0.70;  ///< [m] raises on a single report
  double yaw_raise_rad = 0.03;       ///< [rad] map-check yaw that raises (~0.2 m at the body ends)
  double yaw_clear_rad = 0.015;      ///< [rad]
  double min_check_inlier_ratio = 0.2;  ///< [0, 1] below: the map check is not trusted
  double inlier_raise = 0.25;           ///< [0, 1] prior inlier ratio counted as low
  double inlier_clear = 0.40;           ///< [0, 1]
  double residual_raise_m = 0.20;       ///< [m] prior residual RMS counted as high
  double sigma_raise_m = 0.50;          ///< [m] position sigma counted as high
  double health_jump_m = 0.50;          ///< [m] the agent's max_pose_jump_m that raises
  double max_speed_mps = 15.0;          ///< [m/s] implied speed between pose samples
  double max_accel_mps2 = 6.0;          ///< [m/s^2] allowed departure from constant velocity
  double jump_margin_m = 0.30;          ///< [m] tolerance on both limits (noise, stamp jitter)
  double max_pose_gap_s = 1.0;          ///< [s] longer gaps between poses are not checked
  double jump_hold_s = 3.0;             ///< [s] a jump keeps the rule from clearing this long
  LatchParams latch{0.5, 3.0, 5.0};
};

/// Throws std::invalid_argument naming the field at fault.
void validate(const DriftParams& params);

class DriftRule : public LatchedRule<DriftParams> {
 public:
  using LatchedRule::LatchedRule;

  RuleOutcome onHealth(const HealthReport& health, StampNs now_ns);
  /// Kinematic check against the previous pose sample (by sensor stamp).
  RuleOutcome onPose(const PoseReport& pose, StampNs now_ns);

  StampNs raisedNs() const { return latch_.raisedNs(); }

 private:
  std::optional<PoseReport> last_pose_;
  StampNs last_jump_ns_ = 0;
  bool jumped_ = false;
};

}  // namespace duloc::monitor
