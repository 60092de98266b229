// MAP_STALE per tile from several vehicles' change evidence over time (see map_stale_rule.hpp).
#include "duloc/monitor/map_stale_rule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "param_check.hpp"

namespace duloc::monitor {

void validate(const MapStaleParams& p) {
  detail::requireOrdered(p.share_clear, p.share_raise, "map_stale.share");
  if (p.share_raise > 1.0) throw std::invalid_argument("map_stale.share_raise: at most 1");
  detail::requireNonNegative(p.share_clear, "map_stale.share_clear");
  if (p.min_vehicles < 1) throw std::invalid_argument("map_stale.min_vehicles: at least 1");
  if (p.min_passes < 1) throw std::invalid_argument("map_stale.min_passes: at least 1");
  if (p.clear_reports < 1) throw std::invalid_argument("map_stale.clear_reports: at least 1");
  detail::requireNonNegative(p.pass_gap_s, "map_stale.pass_gap_s");
  detail::requireNonNegative(p.window_s, "map_stale.window_s");
  detail::requireNonNegative(p.min_active_s, "map_stale.min_active_s");
  detail::requireNonNegative(p.clear_quiet_s, "map_stale.clear_quiet_s");
}

void TileStaleRule::forget(StampNs now_ns) {
  while (!stale_.empty() && now_ns - stale_.front().at_ns > fromSeconds(params_.window_s)) {
    stale_.pop_front();
  }
}

bool TileStaleRule::enough() const {
  if (vehiclesReporting() >= params_.min_vehicles) return true;
  std::map<std::string, std::pair<int, StampNs>> passes;  // vehicle -> (passes, last pass start)
  for (const auto& s : stale_) {
    auto it = passes.find(s.vehicle_id);
    if (it == passes.end()) {
      passes[s.vehicle_id] = {1, s.at_ns};
    } else if (s.at_ns - it->second.second >= fromSeconds(params_.pass_gap_s)) {
      it->second = {it->second.first + 1, s.at_ns};
    }
  }
  for (const auto& [vehicle, count] : passes) {
    if (count.first >= params_.min_passes) return true;
  }
  return false;
}

int TileStaleRule::vehiclesReporting() const {
  std::set<std::string> vehicles;
  for (const auto& s : stale_) vehicles.insert(s.vehicle_id);
  return static_cast<int>(vehicles.size());
}

double TileStaleRule::staleShare() const {
  if (stale_.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& s : stale_) sum += s.share;
  return sum / static_cast<double>(stale_.size());
}

RuleOutcome TileStaleRule::onEvidence(const std::string& vehicle_id, const TileEvidence& e,
                                      StampNs now_ns) {
  RuleOutcome out;
  out.tile_id = e.tile_id;
  forget(now_ns);
  if (e.unexplained > e.points) return out;
  if (e.points < params_.min_points) {
    ++tally_.thin_reports;
    return out;
  }
  const double share = static_cast<double>(e.unexplained) / static_cast<double>(e.points);
  out.value = share;
  ++tally_.reports;
  tally_.max_share = std::max(tally_.max_share, share);
  tally_.last_share = share;
  tally_.vehicles.insert(vehicle_id);
  if (share >= params_.share_raise) {
    ++tally_.stale_reports;
    stale_.push_back({vehicle_id, now_ns, share});
    explained_in_row_ = 0;
    explained_by_.clear();
    last_stale_ns_ = now_ns;
    if (!active_ && enough()) {
      active_ = true;
      raised_ns_ = now_ns;
      out.event = LatchEvent::kRaised;
      out.value = staleShare();
      out.message = fmt::format(
          "{:.0f} % of the tile's points unexplained by the prior map, from {} vehicle(s) "
          "over {} report(s)",
          100.0 * out.value, vehiclesReporting(), stale_.size());
    }
    return out;
  }
  if (share < params_.share_clear) {
    ++explained_in_row_;
    explained_by_.insert(vehicle_id);
  }
  const bool explained = explained_in_row_ >= params_.clear_reports &&
                         static_cast<int>(explained_by_.size()) >= params_.min_vehicles &&
                         now_ns - last_stale_ns_ >= fromSeconds(params_.clear_quiet_s);
  if (active_ && explained && now_ns - raised_ns_ >= fromSeconds(params_.min_active_s)) {
    active_ = false;
    stale_.clear();
    explained_by_.clear();
    out.event = LatchEvent::kCleared;
    out.message = fmt::format(
        "cleared: no stale evidence for {:.0f} s, {} reports from {} vehicles explained by the "
        "prior map",
        toSeconds(now_ns - last_stale_ns_), explained_in_row_, params_.min_vehicles);
  }
  return out;
}

RuleOutcome TileStaleRule::onNewVersion(StampNs /*now_ns*/) {
  RuleOutcome out;
  stale_.clear();
  explained_in_row_ = 0;
  explained_by_.clear();
  if (active_) {
    active_ = false;
    out.event = LatchEvent::kCleared;
    out.message = "cleared: the manifest has a new version of the tile";
  }
  return out;
}

}  // namespace duloc::monitor
