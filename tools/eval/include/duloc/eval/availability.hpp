// Availability: the share of ground-truth time during which the localization was good, i.e.
// covered by an estimate whose translation error is within a threshold.
//
// Definition. Ground-truth time is the sum of the intervals [g_i, g_i+1] between consecutive
// ground-truth poses, leaving out intervals longer than max_gt_gap_s (ground-truth gaps). An
// interval is covered when some scored estimate with translation error <= threshold_m has its
// stamp in [g_i - max_dt_s, g_i+1 + max_dt_s]. availability = covered time / ground-truth time.
// Estimates that are missing (dropouts, a late start, an early stop) or off by more than the
// threshold leave their intervals uncovered, so availability falls by the time they span.
#pragma once

#include <vector>

#include "duloc/common/trajectory.hpp"
#include "duloc/eval/pose_error.hpp"

namespace duloc::eval {

struct AvailabilityParams {
  double threshold_m = 0.2;  ///< [m] largest translation error that counts as available
  /// [s] how far outside a GT interval an estimate may lie and still cover it, so that estimates
  /// slower than the ground truth (10-20 Hz against 50 Hz) can cover every interval.
  double max_dt_s = 0.05;
  double max_gt_gap_s = 0.1;  ///< [s] longer GT intervals are gaps, not ground-truth time

  /// Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
};

struct Availability {
  double share = 0.0;      ///< covered / ground-truth time, 0..1 (0 when there is no GT time)
  double covered_s = 0.0;  ///< [s]
  double gt_time_s = 0.0;  ///< [s]
};

/// `errors` in any order; only their stamps and translation errors are used.
Availability computeAvailability(const Trajectory& gt, const std::vector<PoseError>& errors,
                                 const AvailabilityParams& params = {});

}  // namespace duloc::eval
