// Association of estimated poses with ground truth by timestamp: the ground truth is
// interpolated at each estimate stamp, so estimates need not share the ground truth's rate.
#pragma once

#include <cstddef>
#include <vector>

#include "duloc/common/trajectory.hpp"

namespace duloc::eval {

struct AssociationParams {
  /// Longest ground-truth interval [s] the ground truth is interpolated across; an estimate
  /// inside a longer one lies in a ground-truth gap and is skipped. 0.1 s = five 50 Hz periods.
  double max_gt_gap_s = 0.1;  ///< [s]

  /// Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
};

/// One estimate and the ground truth at the same stamp (both T_map_imu).
struct PosePair {
  StampedPose gt;   ///< ground truth, interpolated at est.stamp
  StampedPose est;  ///< the estimate as given (or after alignment)
};

struct Association {
  std::vector<PosePair> pairs;         ///< in estimate order (increasing stamp)
  std::size_t estimates_total = 0;     ///< poses in the estimate trajectory
  std::size_t skipped_outside_gt = 0;  ///< estimates before the first or after the last GT pose
  std::size_t skipped_gt_gap = 0;      ///< estimates inside a GT interval longer than max_gt_gap_s
};

/// Pairs every estimate pose with the ground truth interpolated at its stamp
/// (Trajectory::interpolate: linear position, slerp orientation). Never throws on missing
/// overlap: the result then has no pairs and the skipped counts say why.
Association associate(const Trajectory& gt, const Trajectory& est,
                      const AssociationParams& params = {});

}  // namespace duloc::eval
