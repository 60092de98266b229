// MAP_STALE per tile from several vehicles' per-sub-cell change evidence over time (see
// map_stale_rule.hpp).
#include "duloc/monitor/map_stale_rule.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "param_check.hpp"

namespace duloc::monitor {

void validate(const MapStaleParams& p) {
  detail::requireOrdered(p.share_clear, p.share_raise, "map_stale.share");
  if (p.share_raise > 1.0) throw std::invalid_argument("map_stale.share_raise: at most 1");
  detail::requireNonNegative(p.share_clear, "map_stale.share_clear");
  if (p.min_stale_ratio < 0.0 || p.min_stale_ratio > 1.0) {
    throw std::invalid_argument("map_stale.min_stale_ratio: in [0, 1]");
  }
  if (p.min_vehicles < 1) throw std::invalid_argument("map_stale.min_vehicles: at least 1");
  if (p.one_vehicle_reports < 1)
    throw std::invalid_argument("map_stale.one_vehicle_reports: at least 1");
  if (p.clear_reports < 1) throw std::invalid_argument("map_stale.clear_reports: at least 1");
  detail::requireNonNegative(p.one_vehicle_span_s, "map_stale.one_vehicle_span_s");
  detail::requireNonNegative(p.window_s, "map_stale.window_s");
  detail::requireNonNegative(p.min_active_s, "map_stale.min_active_s");
  detail::requireNonNegative(p.clear_quiet_s, "map_stale.clear_quiet_s");
}

namespace {

/// The report's sub-cells; a report without any is one sub-cell covering the tile.
std::vector<CellEvidence> cellsOf(const TileEvidence& e) {
  if (!e.cells.empty()) return e.cells;
  return {CellEvidence{0, 0, e.points, e.unexplained}};
}

}  // namespace

void TileStaleRule::forget(StampNs now_ns) {
  for (auto it = cells_.begin(); it != cells_.end();) {
    auto& reports = it->second;
    while (!reports.empty() && now_ns - reports.front().at_ns > fromSeconds(params_.window_s)) {
      reports.pop_front();
    }
    it = reports.empty() ? cells_.erase(it) : std::next(it);
  }
}

bool TileStaleRule::enough(const std::deque<CellReport>& reports) const {
  std::map<std::string, std::pair<int, std::pair<StampNs, StampNs>>>
      stale;  // vehicle -> (n, first, last)
  for (const auto& r : reports) {
    if (!r.stale) continue;
    const auto it = stale.try_emplace(r.vehicle_id, 0, std::make_pair(r.at_ns, r.at_ns)).first;
    ++it->second.first;
    it->second.second.second = r.at_ns;
  }
  int stale_reports = 0;
  for (const auto& [vehicle, s] : stale) stale_reports += s.first;
  if (stale_reports < params_.min_stale_ratio * static_cast<double>(reports.size())) return false;
  if (static_cast<int>(stale.size()) >= params_.min_vehicles) return true;
  for (const auto& [vehicle, s] : stale) {
    if (s.first >= params_.one_vehicle_reports &&
        s.second.second - s.second.first >= fromSeconds(params_.one_vehicle_span_s)) {
      return true;
    }
  }
  return false;
}

auto TileStaleRule::count(const std::string& vehicle_id, const TileEvidence& e, StampNs now_ns)
    -> std::pair<bool, const std::deque<CellReport>*> {
  bool any_counted = false;
  bool any_stale = false;
  const std::deque<CellReport>* raising = nullptr;
  for (const CellEvidence& c : cellsOf(e)) {
    if (c.unexplained > c.points || c.points < params_.cell_min_points) continue;
    const double share = static_cast<double>(c.unexplained) / static_cast<double>(c.points);
    const bool stale =
        c.unexplained >= params_.cell_min_unexplained && share >= params_.share_raise;
    auto& reports = cells_[{c.ix, c.iy}];
    reports.push_back({vehicle_id, now_ns, share, stale});
    tally_.max_share = std::max(tally_.max_share, share);
    tally_.last_share = any_counted ? std::max(tally_.last_share, share) : share;
    any_counted = true;
    any_stale = any_stale || stale;
    if (stale && raising == nullptr && enough(reports)) raising = &reports;
  }
  if (!any_counted) {
    ++tally_.thin_reports;
  } else {
    ++tally_.reports;
    tally_.stale_reports += any_stale ? 1 : 0;
    tally_.vehicles.insert(vehicle_id);
  }
  return {any_stale, raising};
}

int TileStaleRule::vehiclesReporting() const {
  std::set<std::string> vehicles;
  for (const auto& [key, reports] : cells_) {
    for (const auto& r : reports) {
      if (r.stale) vehicles.insert(r.vehicle_id);
    }
  }
  return static_cast<int>(vehicles.size());
}

double TileStaleRule::staleShare() const {
  double sum = 0.0;
  int n = 0;
  for (const auto& [key, reports] : cells_) {
    for (const auto& r : reports) {
      if (!r.stale) continue;
      sum += r.share;
      ++n;
    }
  }
  return n == 0 ? 0.0 : sum / n;
}

RuleOutcome TileStaleRule::onEvidence(const std::string& vehicle_id, const TileEvidence& e,
                                      StampNs now_ns) {
  RuleOutcome out;
  out.tile_id = e.tile_id;
  forget(now_ns);
  if (e.unexplained > e.points) return out;
  const auto [any_stale, raising] = count(vehicle_id, e, now_ns);
  out.value = tally_.last_share;
  if (!any_stale) return onExplaining(vehicle_id, e, now_ns);
  explained_in_row_ = 0;
  explained_by_.clear();
  last_stale_ns_ = now_ns;
  if (!active_ && raising != nullptr) {
    active_ = true;
    raised_ns_ = now_ns;
    std::set<std::string> vehicles;
    int stale = 0;
    for (const auto& r : *raising) {
      if (!r.stale) continue;
      vehicles.insert(r.vehicle_id);
      ++stale;
    }
    out.event = LatchEvent::kRaised;
    out.value = staleShare();
    out.message = fmt::format(
        "{:.0f} % of a {:g} m sub-cell's points unexplained by the prior map, from {} vehicle(s) "
        "in "
        "{} of its {} report(s)",
        100.0 * out.value, e.cells.empty() ? 0.0 : e.cell_m, vehicles.size(), stale,
        raising->size());
  }
  return out;
}

RuleOutcome TileStaleRule::onExplaining(const std::string& vehicle_id, const TileEvidence& e,
                                        StampNs now_ns) {
  RuleOutcome out;
  out.tile_id = e.tile_id;
  out.value = tally_.last_share;
  if (e.points >= params_.min_points &&
      static_cast<double>(e.unexplained) < params_.share_clear * static_cast<double>(e.points)) {
    ++explained_in_row_;
    explained_by_.insert(vehicle_id);
  }
  const bool explained = explained_in_row_ >= params_.clear_reports &&
                         static_cast<int>(explained_by_.size()) >= params_.min_vehicles &&
                         now_ns - last_stale_ns_ >= fromSeconds(params_.clear_quiet_s);
  if (active_ && explained && now_ns - raised_ns_ >= fromSeconds(params_.min_active_s)) {
    active_ = false;
    cells_.clear();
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
  cells_.clear();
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
