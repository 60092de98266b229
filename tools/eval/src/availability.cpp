// Share of ground-truth time covered by good estimates (definition in availability.hpp).
#include "duloc/eval/availability.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace duloc::eval {
namespace {

void requirePositive(double value, const char* field, bool allow_zero) {
  if (!std::isfinite(value) || value < 0.0 || (!allow_zero && value == 0.0)) {
    throw std::invalid_argument(std::string("AvailabilityParams.") + field + " must be " +
                                (allow_zero ? ">= 0" : "> 0") + ", got " + std::to_string(value));
  }
}

}  // namespace

void AvailabilityParams::validate() const {
  requirePositive(threshold_m, "threshold_m", true);
  requirePositive(max_dt_s, "max_dt_s", true);
  requirePositive(max_gt_gap_s, "max_gt_gap_s", false);
}

Availability computeAvailability(const Trajectory& gt, const std::vector<PoseError>& errors,
                                 const AvailabilityParams& params) {
  params.validate();
  std::vector<StampNs> good_stamps;
  for (const PoseError& error : errors) {
    if (error.translation_m <= params.threshold_m) good_stamps.push_back(error.stamp);
  }
  std::sort(good_stamps.begin(), good_stamps.end());
  const StampNs max_dt_ns = fromSeconds(params.max_dt_s);
  const StampNs max_gap_ns = fromSeconds(params.max_gt_gap_s);
  StampNs gt_time_ns = 0;
  StampNs covered_ns = 0;
  const auto& poses = gt.poses();
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const StampNs begin = poses[i - 1].stamp;
    const StampNs end = poses[i].stamp;
    if (end - begin > max_gap_ns) continue;
    gt_time_ns += end - begin;
    const auto first = std::lower_bound(good_stamps.begin(), good_stamps.end(), begin - max_dt_ns);
    if (first != good_stamps.end() && *first <= end + max_dt_ns) covered_ns += end - begin;
  }
  Availability result;
  result.gt_time_s = toSeconds(gt_time_ns);
  result.covered_s = toSeconds(covered_ns);
  result.share =
      gt_time_ns > 0 ? static_cast<double>(covered_ns) / static_cast<double>(gt_time_ns) : 0.0;
  return result;
}

}  // namespace duloc::eval
