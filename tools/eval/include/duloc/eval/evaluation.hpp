// The whole evaluation of one estimate against ground truth, in process: association,
// optional alignment, per-pose errors, statistics and availability. duloc-eval is a thin
// front end to evaluate(); the fleet report calls it on trajectories it already holds.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "duloc/common/logger.hpp"
#include "duloc/common/trajectory.hpp"
#include "duloc/eval/availability.hpp"
#include "duloc/eval/metrics.hpp"
#include "duloc/eval/pose_error.hpp"

namespace duloc::eval {

struct EvalParams {
  bool align = false;         ///< SE(3) Umeyama alignment of the estimate onto GT (evo's -a)
  double max_gt_gap_s = 0.1;  ///< [s] see AssociationParams
  double threshold_m = 0.2;   ///< [m] availability error threshold, see AvailabilityParams
  double max_dt_s = 0.05;     ///< [s] availability time tolerance, see AvailabilityParams

  /// Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
};

struct EvalReport {
  EvalParams params;
  Metrics metrics;
  Availability availability;
  std::vector<PoseError> errors;  ///< one per scored estimate, in stamp order
  std::size_t estimates_total = 0;
  std::size_t skipped_outside_gt = 0;
  std::size_t skipped_gt_gap = 0;
  /// Identity unless params.align; then the alignment applied to the estimate.
  Eigen::Isometry3d T_map_estmap = Eigen::Isometry3d::Identity();
};

/// Throws std::runtime_error when no estimate pose can be scored (no time overlap, or every
/// overlapping estimate falls in a ground-truth gap), and std::invalid_argument for bad params
/// or a degenerate alignment.
EvalReport evaluate(const Trajectory& gt, const Trajectory& est, const EvalParams& params = {},
                    const Logger& logger = {});

}  // namespace duloc::eval
