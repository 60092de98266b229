// Timestamp association with ground-truth interpolation.
#include "duloc/eval/association.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace duloc::eval {

void AssociationParams::validate() const {
  if (!std::isfinite(max_gt_gap_s) || max_gt_gap_s <= 0.0) {
    throw std::invalid_argument("AssociationParams.max_gt_gap_s must be > 0 s, got " +
                                std::to_string(max_gt_gap_s));
  }
}

Association associate(const Trajectory& gt, const Trajectory& est,
                      const AssociationParams& params) {
  params.validate();
  Association result;
  result.estimates_total = est.size();
  const StampNs max_gap_ns = fromSeconds(params.max_gt_gap_s);
  for (const StampedPose& est_pose : est.poses()) {
    if (gt.empty() || est_pose.stamp < gt.startStamp() || est_pose.stamp > gt.endStamp()) {
      ++result.skipped_outside_gt;
      continue;
    }
    // Inside the span, interpolate() only fails where the neighbours are too far apart.
    const auto gt_pose = gt.interpolate(est_pose.stamp, max_gap_ns);
    if (!gt_pose) {
      ++result.skipped_gt_gap;
      continue;
    }
    result.pairs.push_back(PosePair{*gt_pose, est_pose});
  }
  return result;
}

}  // namespace duloc::eval
