// Arc length over time along a route: speed up to the limit, slower through corners so that the
// lateral acceleration and the steering speed d(curvature)/dt stay bounded, dwells at the stops,
// bounded acceleration, deceleration and jerk. Built in two steps:
//  1. an acceleration-limited profile s0(t) (forward/backward pass over speed caps on a 0.1 m
//     grid; piecewise constant acceleration in time), and
//  2. its moving average over a window T = 1.05 * (max_accel + max_decel) / max_jerk:
//     s(t) = 1/T * integral of s0 over [t - T/2, t + T/2]. Averaging keeps speed and
//     acceleration within their limits, bounds jerk by (max_accel + max_decel) / T (5 % under
//     max_jerk, room for the trajectory's interpolation), makes s(t)
//     C2, and leaves stop positions exact (a dwell longer than T keeps s constant). Corner caps are
//     widened by max_speed * T on both sides so that averaging never carries a faster speed into
//     a corner.
#pragma once

#include <vector>

#include "duloc/sim/motion/motion_params.hpp"
#include "duloc/sim/motion/path.hpp"
#include "duloc/sim/motion/route.hpp"

namespace duloc::sim {

class SpeedProfile {
 public:
  struct State {
    double s = 0.0;  ///< arc length [m]
    double v = 0.0;  ///< ds/dt [m/s]
    double a = 0.0;  ///< d2s/dt2 [m/s^2]
    double j = 0.0;  ///< d3s/dt3 [m/s^3]
  };

  /// A dwell of the smoothed profile: exactly at rest at s over [begin_s, end_s].
  struct Rest {
    double begin_s = 0.0;  ///< [s]
    double end_s = 0.0;    ///< [s]
    double s = 0.0;        ///< [m]
  };

  /// At rest at s = 0 for initial_rest_s, then along the path with its stops, at rest at its end.
  SpeedProfile(const Path& path, const std::vector<RouteStop>& stops, const MotionLimits& limits,
               double initial_rest_s);

  /// Smoothed state at time t [s]; any t (at rest before the start and after the end). O(log n).
  State at(double t) const;
  double window() const { return window_; }
  /// Time after which the vehicle rests at the end of the path [s].
  double endTime() const;
  /// The stops' dwells longer than the window, in time order (not the initial rest).
  const std::vector<Rest>& rests() const { return rests_; }

 private:
  struct Segment {  // constant acceleration of the unsmoothed profile from t0
    double t0 = 0.0;
    double s0 = 0.0;
    double v0 = 0.0;
    double a = 0.0;
    long double integral0 =
        0.0L;  // integral of s0 from 0 to t0 [m s]; long double as it grows large
  };
  struct Raw {
    double s = 0.0;
    double v = 0.0;
    double a = 0.0;
    long double integral = 0.0L;
  };
  void buildSegments(const std::vector<double>& speeds, double cell,
                     const std::vector<double>& dwell_at_point, double initial_rest);
  void push(double duration, double s0, double v0, double a);
  Raw raw(double t) const;

  std::vector<Segment> segments_;
  std::vector<Rest> rests_;
  double end_time_ = 0.0;
  double end_s_ = 0.0;
  long double end_integral_ = 0.0L;
  double window_ = 0.0;
};

}  // namespace duloc::sim
