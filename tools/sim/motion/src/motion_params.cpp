// Range checks of the motion parameters, done once where a plan starts.
#include "duloc/sim/motion/motion_params.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace duloc::sim {
namespace {

void requirePositive(double value, const char* field) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(
        fmt::format("{} must be positive and finite, got {}", field, value));
  }
}

void requireRange(double value, double low, double high, const char* field) {
  if (!(value >= low && value <= high)) {
    throw std::invalid_argument(
        fmt::format("{} must lie in [{}, {}], got {}", field, low, high, value));
  }
}

}  // namespace

void validate(const MotionLimits& limits) {
  requirePositive(limits.max_speed, "MotionLimits.max_speed");
  requirePositive(limits.max_accel, "MotionLimits.max_accel");
  requirePositive(limits.max_decel, "MotionLimits.max_decel");
  requirePositive(limits.max_jerk, "MotionLimits.max_jerk");
  requirePositive(limits.max_lateral_accel, "MotionLimits.max_lateral_accel");
  requirePositive(limits.min_turn_radius, "MotionLimits.min_turn_radius");
  requirePositive(limits.curvature_rate, "MotionLimits.curvature_rate");
  requireRange(limits.max_curvature_rate, limits.curvature_rate, 1e3,
               "MotionLimits.max_curvature_rate");
  requirePositive(limits.max_curvature_change, "MotionLimits.max_curvature_change");
}

void validate(const RouteParams& params) {
  requireRange(params.stop_probability, 0.0, 1.0, "RouteParams.stop_probability");
  requireRange(params.min_dwell_s, 0.0, 1e6, "RouteParams.min_dwell_s");
  requireRange(params.max_dwell_s, params.min_dwell_s, 1e6, "RouteParams.max_dwell_s");
  requireRange(params.initial_rest_s, 0.0, 1e6, "RouteParams.initial_rest_s");
  requireRange(params.footprint_length_ratio, 0.0, 1.0, "RouteParams.footprint_length_ratio");
  requireRange(params.footprint_width_ratio, 0.0, 1.0, "RouteParams.footprint_width_ratio");
  requireRange(params.lane_margin, 0.0, 1e3, "RouteParams.lane_margin");
  requireRange(params.grid_rate_hz, 10.0, 1e4, "RouteParams.grid_rate_hz");
  if (params.body_motion.enabled) validate(params.body_motion.suspension);
}

}  // namespace duloc::sim
