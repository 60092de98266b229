// DRIFT from the health signals and the kinematics of the pose stream (see drift_rule.hpp).
#include "duloc/monitor/drift_rule.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "param_check.hpp"

namespace duloc::monitor {

namespace {

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& part : parts) out += (out.empty() ? "" : "; ") + part;
  return out;
}

/// Departure [m] of `pose` from the constant-velocity prediction out of `previous`.
double departureFromPrediction(const PoseReport& previous, const PoseReport& pose, double dt_s) {
  double sum = 0.0;
  for (int i = 0; i < 2; ++i) {  // horizontal: z follows the terrain
    const double predicted = previous.p_map_imu[i] + previous.v_map[i] * dt_s;
    const double d = pose.p_map_imu[i] - predicted;
    sum += d * d;
  }
  return std::sqrt(sum);
}

}  // namespace

void validate(const DriftParams& p) {
  detail::requireNonNegative(p.offset_raise_m, "drift.offset_raise_m");
  detail::requireOrdered(p.offset_clear_m, p.offset_raise_m, "drift.offset");
  detail::requireOrdered(p.offset_raise_m, p.offset_immediate_m, "drift.offset_immediate_m");
  detail::requireOrdered(p.yaw_clear_rad, p.yaw_raise_rad, "drift.yaw");
  detail::requireOrdered(p.inlier_raise, p.inlier_clear, "drift.inlier (raise below clear)");
  detail::requireNonNegative(p.residual_raise_m, "drift.residual_raise_m");
  detail::requireNonNegative(p.sigma_raise_m, "drift.sigma_raise_m");
  detail::requireNonNegative(p.health_jump_m, "drift.health_jump_m");
  detail::requireNonNegative(p.max_speed_mps, "drift.max_speed_mps");
  detail::requireNonNegative(p.max_accel_mps2, "drift.max_accel_mps2");
  detail::requireNonNegative(p.jump_margin_m, "drift.jump_margin_m");
  detail::requireNonNegative(p.max_pose_gap_s, "drift.max_pose_gap_s");
  detail::requireNonNegative(p.jump_hold_s, "drift.jump_hold_s");
  validate(p.latch, "drift.latch");
}

RuleOutcome DriftRule::onHealth(const HealthReport& h, StampNs now_ns) {
  const DriftParams& p = params_;
  const bool check_trusted = h.map_check_inlier_ratio >= p.min_check_inlier_ratio;
  const double offset = check_trusted ? h.map_check_offset_m : 0.0;
  const double yaw = check_trusted ? std::abs(h.map_check_yaw_rad) : 0.0;
  const bool lost = h.state == static_cast<int>(VehicleState::kLost);
  const bool low_inliers = h.prior_inlier_ratio < p.inlier_raise;
  const bool weak_fit =
      h.prior_residual_rms_m > p.residual_raise_m || h.position_sigma_m > p.sigma_raise_m;
  const bool recent_jump = jumped_ && now_ns - last_jump_ns_ < fromSeconds(p.jump_hold_s);

  std::vector<std::string> why;
  if (offset > p.offset_raise_m) {
    why.push_back(fmt::format("map check offset {:.2f} m > {:.2f} m", offset, p.offset_raise_m));
  }
  if (yaw > p.yaw_raise_rad) {
    why.push_back(fmt::format("map check yaw {:.3f} rad > {:.3f} rad", yaw, p.yaw_raise_rad));
  }
  if (lost) why.push_back("state LOST" + (h.reason.empty() ? "" : " (" + h.reason + ")"));
  if (low_inliers && weak_fit) {
    why.push_back(fmt::format("prior inlier ratio {:.2f}, residual {:.2f} m, sigma {:.2f} m",
                              h.prior_inlier_ratio, h.prior_residual_rms_m, h.position_sigma_m));
  }
  if (h.max_pose_jump_m > p.health_jump_m) {
    why.push_back(fmt::format("pose jump {:.2f} m > {:.2f} m", h.max_pose_jump_m, p.health_jump_m));
  }
  const bool bad = !why.empty();
  const bool good = offset < p.offset_clear_m && yaw < p.yaw_clear_rad && !lost &&
                    !(h.prior_inlier_ratio < p.inlier_clear && weak_fit) &&
                    h.max_pose_jump_m <= p.health_jump_m && !recent_jump;

  RuleOutcome out;
  out.value = offset;
  out.event = offset > p.offset_immediate_m ? latch_.raiseNow(now_ns)
                                            : latch_.observe(bad, good, now_ns, p.latch);
  if (out.event == LatchEvent::kRaised) out.message = joined(why);
  if (out.event == LatchEvent::kCleared) {
    out.message = fmt::format("cleared: map check offset {:.2f} m", offset);
  }
  return out;
}

RuleOutcome DriftRule::onPose(const PoseReport& pose, StampNs now_ns) {
  RuleOutcome out;
  if (pose.state == static_cast<int>(VehicleState::kInitializing)) {
    last_pose_.reset();  // refining the start pose on the map moves it by design
    return out;
  }
  if (last_pose_ && pose.stamp_ns > last_pose_->stamp_ns) {
    const double dt = toSeconds(pose.stamp_ns - last_pose_->stamp_ns);
    if (dt <= params_.max_pose_gap_s) {
      const double dx = pose.p_map_imu[0] - last_pose_->p_map_imu[0];
      const double dy = pose.p_map_imu[1] - last_pose_->p_map_imu[1];
      const double distance = std::hypot(dx, dy);
      const double speed = distance / dt;
      const double departure = departureFromPrediction(*last_pose_, pose, dt);
      // Both limits get the noise margin: with stamps close together (a burst after a stall)
      // centimetres of noise would otherwise imply any speed.
      const bool too_far = distance > params_.max_speed_mps * dt + params_.jump_margin_m;
      const double allowed = 0.5 * params_.max_accel_mps2 * dt * dt + params_.jump_margin_m;
      if (too_far || departure > allowed) {
        jumped_ = true;
        last_jump_ns_ = now_ns;
        out.value = departure;
        out.event = latch_.raiseNow(now_ns);
        if (out.event == LatchEvent::kRaised) {
          out.message = fmt::format(
              "pose jump: {:.2f} m from the constant-velocity prediction over {:.3f} s "
              "(implied speed {:.1f} m/s)",
              departure, dt, speed);
        }
      }
    }
  }
  if (!last_pose_ || pose.stamp_ns > last_pose_->stamp_ns) last_pose_ = pose;
  return out;
}

}  // namespace duloc::monitor
