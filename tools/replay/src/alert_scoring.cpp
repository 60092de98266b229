// Alert scoring against the injected faults and the true errors.
#include "duloc/replay/alert_scoring.hpp"

#include <algorithm>
#include <cmath>

namespace duloc::replay {
namespace {

std::string expectedKind(FaultKind kind) {
  switch (kind) {
    case FaultKind::kImuDropout:
    case FaultKind::kLidarBlackout:
      return "SENSOR_FAULT";
    case FaultKind::kSilent:
      return "OFFLINE";
    default:
      return "";
  }
}

/// [begin, end] of sim time in which alerts on the fault's vehicle are explained by it.
std::pair<double, double> faultWindow(const Fault& f, double end_s, const ScoringParams& p) {
  switch (f.kind) {
    case FaultKind::kSilent:
      return {f.start_s - 0.5, end_s + p.grace_s};
    case FaultKind::kDrift:
      return {0.0, -1.0};  // explained by the true error only
    default:
      return {f.start_s - 0.5, f.start_s + f.duration_s + p.grace_s};
  }
}

const ErrorSeries* seriesOf(const std::vector<ErrorSeries>& errors, const std::string& vehicle) {
  for (const auto& s : errors) {
    if (s.vehicle == vehicle) return &s;
  }
  return nullptr;
}

double maxErrorNear(const ErrorSeries& s, double t, double margin) {
  const auto lo = std::lower_bound(s.t_s.begin(), s.t_s.end(), t - margin);
  const auto hi = std::upper_bound(s.t_s.begin(), s.t_s.end(), t + margin);
  double worst = 0.0;
  for (auto it = lo; it != hi; ++it)
    worst = std::max(worst, s.error_m[static_cast<std::size_t>(it - s.t_s.begin())]);
  return worst;
}

bool explained(const TimedAlert& a, const FaultPlan& plan, const std::vector<ErrorSeries>& errors,
               double end_s, const ScoringParams& p) {
  for (const Fault& f : plan.faults) {
    const bool applies = f.kind == FaultKind::kServerRestart ? false : f.vehicle == a.vehicle;
    if (!applies) continue;
    const auto [begin, end] = faultWindow(f, end_s, p);
    if (a.raised_s >= begin && a.raised_s <= end) return true;
  }
  if (a.kind == "DRIFT") {
    const ErrorSeries* s = seriesOf(errors, a.vehicle);
    if (s != nullptr && maxErrorNear(*s, a.raised_s, p.explain_margin_s) >= p.explained_error_m)
      return true;
  }
  return false;
}

}  // namespace

std::vector<double> driftCrossings(const ErrorSeries& series, double until_s,
                                   const ScoringParams& params) {
  std::vector<double> crossings;
  bool armed = true;
  double below_since = -1.0;
  for (std::size_t i = 0; i < series.t_s.size() && series.t_s[i] < until_s; ++i) {
    const double e = series.error_m[i];
    if (armed && e >= params.drift_error_m) {
      crossings.push_back(series.t_s[i]);
      armed = false;
      below_since = -1.0;
    } else if (!armed) {
      if (e < params.rearm_error_m) {
        if (below_since < 0.0) below_since = series.t_s[i];
        if (series.t_s[i] - below_since >= params.rearm_s) armed = true;
      } else {
        below_since = -1.0;
      }
    }
  }
  return crossings;
}

AlertScore scoreAlerts(const FaultPlan& plan, const std::vector<ErrorSeries>& errors,
                       const std::vector<TimedAlert>& alerts, double end_s,
                       const ScoringParams& params) {
  AlertScore score;
  for (const Fault& f : plan.faults) {
    FaultOutcome outcome{f, expectedKind(f.kind), false, 0.0};
    if (!outcome.expected_kind.empty()) {
      const auto [begin, end] = faultWindow(f, end_s, params);
      for (const TimedAlert& a : alerts) {
        if (a.vehicle != f.vehicle || a.kind != outcome.expected_kind || a.raised_s < begin ||
            a.raised_s > end)
          continue;
        const double delay = std::max(0.0, a.raised_s - f.start_s);
        if (!outcome.detected || delay < outcome.delay_s) outcome.delay_s = delay;
        outcome.detected = true;
      }
    }
    score.faults.push_back(outcome);
  }
  for (const ErrorSeries& s : errors) {
    double until = end_s;
    for (const Fault& f : plan.faults) {
      if (f.kind == FaultKind::kSilent && f.vehicle == s.vehicle)
        until = std::min(until, f.start_s);
    }
    for (const double t : driftCrossings(s, until, params)) {
      DriftEvent event{s.vehicle, t, false, 0.0};
      for (const TimedAlert& a : alerts) {
        if (a.vehicle != s.vehicle || a.kind != "DRIFT") continue;
        if (a.raised_s <= t + params.drift_deadline_s && a.cleared_s >= t) {
          const double delay = std::max(0.0, a.raised_s - t);
          if (!event.detected || delay < event.delay_s) event.delay_s = delay;
          event.detected = true;
        }
      }
      score.drift_events.push_back(event);
    }
  }
  for (const TimedAlert& a : alerts) {
    if (a.vehicle.empty() && !a.tile.empty()) continue;       // tile alerts: see tile staleness
    if (a.raised_s >= end_s - params.end_margin_s) continue;  // the fleet stopping
    (explained(a, plan, errors, end_s, params) ? score.explained_alerts : score.false_alerts)
        .push_back(a);
  }
  return score;
}

}  // namespace duloc::replay
