// The evaluation pipeline: associate, align (optionally), score, summarize.
#include "duloc/eval/evaluation.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "duloc/eval/alignment.hpp"
#include "duloc/eval/association.hpp"

namespace duloc::eval {
namespace {

AvailabilityParams availabilityParams(const EvalParams& params) {
  AvailabilityParams result;
  result.threshold_m = params.threshold_m;
  result.max_dt_s = params.max_dt_s;
  result.max_gt_gap_s = params.max_gt_gap_s;
  return result;
}

std::string spanText(const Trajectory& trajectory) {
  if (trajectory.empty()) return "no poses";
  return fmt::format("{} poses, {} s to {} s", trajectory.size(),
                     formatSeconds(trajectory.startStamp()), formatSeconds(trajectory.endStamp()));
}

std::string noPairsMessage(const Trajectory& gt, const Trajectory& est,
                           const Association& association, const EvalParams& params) {
  if (association.skipped_gt_gap == 0) {
    return fmt::format("the trajectories do not overlap in time (ground truth: {}; estimate: {})",
                       spanText(gt), spanText(est));
  }
  return fmt::format(
      "no estimate pose can be scored: {} lie outside the ground-truth span and {} in "
      "ground-truth gaps longer than {} s (ground truth: {}; estimate: {})",
      association.skipped_outside_gt, association.skipped_gt_gap, params.max_gt_gap_s, spanText(gt),
      spanText(est));
}

}  // namespace

void EvalParams::validate() const {
  AssociationParams{max_gt_gap_s}.validate();
  availabilityParams(*this).validate();
}

EvalReport evaluate(const Trajectory& gt, const Trajectory& est, const EvalParams& params,
                    const Logger& logger) {
  params.validate();
  Association association = associate(gt, est, AssociationParams{params.max_gt_gap_s});
  if (association.pairs.empty()) {
    throw std::runtime_error(noPairsMessage(gt, est, association, params));
  }
  if (association.skipped_outside_gt + association.skipped_gt_gap > 0) {
    logger.info("skipped {} of {} estimate poses: {} outside the ground-truth span, {} in gaps",
                association.skipped_outside_gt + association.skipped_gt_gap,
                association.estimates_total, association.skipped_outside_gt,
                association.skipped_gt_gap);
  }

  EvalReport report;
  report.params = params;
  report.estimates_total = association.estimates_total;
  report.skipped_outside_gt = association.skipped_outside_gt;
  report.skipped_gt_gap = association.skipped_gt_gap;
  if (params.align) {
    report.T_map_estmap = umeyamaAlignment(association.pairs);
    applyAlignment(report.T_map_estmap, association.pairs);
    logger.debug("alignment translation [{:.4f}, {:.4f}, {:.4f}] m",
                 report.T_map_estmap.translation().x(), report.T_map_estmap.translation().y(),
                 report.T_map_estmap.translation().z());
  }
  report.errors = poseErrors(association.pairs);
  report.metrics = summarize(report.errors);
  report.availability = computeAvailability(gt, report.errors, availabilityParams(params));
  return report;
}

}  // namespace duloc::eval
