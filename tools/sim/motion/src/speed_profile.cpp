// Speed caps from the path's corners and stops, the forward/backward pass, and the windowed
// evaluation of the resulting piecewise-constant-acceleration profile.
#include "duloc/sim/motion/speed_profile.hpp"

#include <algorithm>
#include <cmath>

namespace duloc::sim {
namespace {

constexpr double kCell = 0.1;  // [m] grid of the forward/backward pass
// The trajectory's quintic interpolation overshoots a jerk step by ~2 %; the wider window
// keeps the interpolated jerk under the limit.
constexpr double kWindowMargin = 1.05;

struct Zone {
  double s_begin = 0.0;
  double s_end = 0.0;
  double peak_curvature = 0.0;
  double peak_sharpness = 0.0;
};

// Runs of consecutive curved pieces (a corner's clothoid-arc-clothoid) as zones.
std::vector<Zone> curvedZones(const Path& path) {
  std::vector<Zone> zones;
  bool open = false;
  for (const PathPiece& piece : path.pieces()) {
    const double peak = std::max(std::abs(piece.curvature0),
                                 std::abs(piece.curvature0 + piece.sharpness * piece.length));
    if (peak == 0.0) {
      open = false;
      continue;
    }
    if (!open) zones.push_back({piece.s_begin, piece.s_begin, 0.0});
    open = true;
    zones.back().s_end = piece.s_begin + piece.length;
    zones.back().peak_curvature = std::max(zones.back().peak_curvature, peak);
    zones.back().peak_sharpness = std::max(zones.back().peak_sharpness, std::abs(piece.sharpness));
  }
  return zones;
}

std::vector<double> speedCaps(const Path& path, const MotionLimits& limits, double margin,
                              std::size_t cells, double cell) {
  std::vector<double> caps(cells + 1, limits.max_speed);
  for (const Zone& zone : curvedZones(path)) {
    double cap =
        std::min(limits.max_speed, std::sqrt(limits.max_lateral_accel / zone.peak_curvature));
    if (zone.peak_sharpness > 0.0)
      cap = std::min(cap, limits.max_curvature_change / zone.peak_sharpness);
    const auto first =
        static_cast<std::size_t>(std::max(0.0, std::floor((zone.s_begin - margin) / cell)));
    const auto last =
        std::min(cells, static_cast<std::size_t>(std::ceil((zone.s_end + margin) / cell)));
    for (std::size_t i = first; i <= last; ++i) caps[i] = std::min(caps[i], cap);
  }
  caps.front() = 0.0;
  caps.back() = 0.0;
  return caps;
}

}  // namespace

SpeedProfile::SpeedProfile(const Path& path, const std::vector<RouteStop>& stops,
                           const MotionLimits& limits, double initial_rest_s) {
  validate(limits);
  window_ = kWindowMargin * (limits.max_accel + limits.max_decel) / limits.max_jerk;
  end_s_ = path.length();
  const auto cells = static_cast<std::size_t>(std::max(1.0, std::ceil(path.length() / kCell)));
  const double cell = path.length() / static_cast<double>(cells);
  std::vector<double> speeds = speedCaps(path, limits, limits.max_speed * window_, cells, cell);
  std::vector<double> dwell(cells + 1, 0.0);
  for (const RouteStop& stop : stops) {
    const auto i = std::min(cells, static_cast<std::size_t>(std::llround(stop.s / cell)));
    speeds[i] = 0.0;
    dwell[i] += stop.dwell_s;
  }
  for (std::size_t i = 0; i < cells; ++i) {
    speeds[i + 1] =
        std::min(speeds[i + 1], std::sqrt(speeds[i] * speeds[i] + 2.0 * limits.max_accel * cell));
  }
  for (std::size_t i = cells; i > 0; --i) {
    speeds[i - 1] =
        std::min(speeds[i - 1], std::sqrt(speeds[i] * speeds[i] + 2.0 * limits.max_decel * cell));
  }
  buildSegments(speeds, cell, dwell, initial_rest_s);
}

void SpeedProfile::push(double duration, double s0, double v0, double a) {
  Segment segment{end_time_, s0, v0, a, end_integral_};
  segments_.push_back(segment);
  const long double dt = duration;
  end_integral_ +=
      static_cast<long double>(s0) * dt + 0.5L * v0 * dt * dt + a * dt * dt * dt / 6.0L;
  end_time_ += duration;
}

void SpeedProfile::buildSegments(const std::vector<double>& speeds, double cell,
                                 const std::vector<double>& dwell_at_point, double initial_rest) {
  // The rest before the start lasts half a window longer so that the average is still at rest
  // at initial_rest.
  push(initial_rest + 0.5 * window_, 0.0, 0.0, 0.0);
  for (std::size_t i = 0; i + 1 < speeds.size(); ++i) {
    const double s = static_cast<double>(i) * cell;
    if (dwell_at_point[i] > 0.0) {
      if (dwell_at_point[i] > window_) {
        rests_.push_back(
            {end_time_ + 0.5 * window_, end_time_ + dwell_at_point[i] - 0.5 * window_, s});
      }
      push(dwell_at_point[i], s, 0.0, 0.0);
    }
    const double v0 = speeds[i];
    const double v1 = speeds[i + 1];
    if (v0 + v1 <= 0.0) continue;  // two stops in one cell: nothing to drive
    push(2.0 * cell / (v0 + v1), s, v0, (v1 * v1 - v0 * v0) / (2.0 * cell));
  }
}

SpeedProfile::Raw SpeedProfile::raw(double t) const {
  if (t <= 0.0) return {0.0, 0.0, 0.0, 0.0L};
  if (t >= end_time_) {
    return {end_s_, 0.0, 0.0, end_integral_ + static_cast<long double>(end_s_) * (t - end_time_)};
  }
  const auto after =
      std::upper_bound(segments_.begin(), segments_.end(), t,
                       [](double value, const Segment& seg) { return value < seg.t0; });
  const Segment& seg = *std::prev(after);
  const double dt = t - seg.t0;
  const long double ldt = dt;
  Raw r;
  r.s = seg.s0 + seg.v0 * dt + 0.5 * seg.a * dt * dt;
  r.v = seg.v0 + seg.a * dt;
  r.a = seg.a;
  r.integral = seg.integral0 + static_cast<long double>(seg.s0) * ldt + 0.5L * seg.v0 * ldt * ldt +
               seg.a * ldt * ldt * ldt / 6.0L;
  return r;
}

SpeedProfile::State SpeedProfile::at(double t) const {
  const double half = 0.5 * window_;
  const Raw before = raw(t - half);
  const Raw after = raw(t + half);
  State state;
  state.s =
      static_cast<double>((after.integral - before.integral) / static_cast<long double>(window_));
  state.v = (after.s - before.s) / window_;
  state.a = (after.v - before.v) / window_;
  state.j = (after.a - before.a) / window_;
  return state;
}

double SpeedProfile::endTime() const { return end_time_ + 0.5 * window_; }

}  // namespace duloc::sim
