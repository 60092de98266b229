// Limits and choices of the simulated vehicles' motion: how fast and how hard they accelerate
// and steer, how often they stop, and how the body sits on the ground. Defaults are those of a
// loaded port IGV on a container terminal's lanes.
#pragma once

#include "duloc/sim/motion/body_motion.hpp"

namespace duloc::sim {

/// Kinematic limits that a route and its speed profile respect.
struct MotionLimits {
  double max_speed = 6.0;          ///< [m/s]
  double max_accel = 0.8;          ///< longitudinal acceleration [m/s^2]
  double max_decel = 1.2;          ///< longitudinal deceleration, positive [m/s^2]
  double max_jerk = 1.0;           ///< longitudinal jerk [m/s^3]
  double max_lateral_accel = 1.0;  ///< [m/s^2]; sets the speed through turns
  double min_turn_radius = 12.0;   ///< radius of the corner arcs [m]
  double curvature_rate = 0.01;  ///< preferred d(curvature)/ds of the clothoid transitions [1/m^2]
  /// Sharpest transitions, taken where a lane is too short for the preferred ones [1/m^2].
  double max_curvature_rate = 0.05;
  /// Bound on d(curvature)/dt (steering speed): slows the vehicle through sharp transitions [1/(m
  /// s)].
  double max_curvature_change = 0.1;
};

/// How a route is chosen and how the trajectory is sampled.
struct RouteParams {
  double stop_probability = 0.3;  ///< chance of a dwell at each node passed (crane, lashing) [0..1]
  double min_dwell_s = 5.0;       ///< [s]
  double max_dwell_s = 20.0;      ///< [s]
  double initial_rest_s = 2.0;  ///< at rest from t = 0, as an estimator's initialisation wants [s]
  /// Wheel base / body length: the contact rectangle whose fitted plane gives z, roll and pitch.
  /// 0 (with footprint_width_ratio 0) uses the ground at the body centre instead.
  double footprint_length_ratio = 0.6;
  double footprint_width_ratio = 0.85;  ///< track / body width
  double lane_margin = 0.05;            ///< corners stay this far inside lane_width / 2 [m]
  double grid_rate_hz = 100.0;          ///< rate of the precomputed states, 144 bytes each [Hz]
  /// Prefer, at each node, the lane driven least often so far: a survey drive that covers the
  /// whole graph instead of a random walk.
  bool cover_lanes = false;
  /// Suspension and road (rails, pavement) on top of the rigid ground contact; off by default.
  BodyMotionParams body_motion;
};

/// Throw std::invalid_argument naming the first field out of range.
void validate(const MotionLimits& limits);
void validate(const RouteParams& params);

}  // namespace duloc::sim
