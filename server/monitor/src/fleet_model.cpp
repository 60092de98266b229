// The fleet model: input checks, per-vehicle tracks, per-tile evidence and the rules, wired
// (see fleet_model.hpp).
#include "duloc/monitor/fleet_model.hpp"

#include <algorithm>

#include "duloc/monitor/report_check.hpp"
#include "fleet_recorder.hpp"
#include "liveliness_book.hpp"
#include "param_check.hpp"
#include "restored_alerts.hpp"
#include "vehicle_track.hpp"

namespace duloc::monitor {

using detail::VehicleTrack;

void validate(const FleetModelParams& p) {
  validate(p.drift);
  validate(p.map_stale);
  validate(p.outdated_tile);
  validate(p.offline);
  validate(p.sensor_fault);
  validate(p.out_of_map);
  detail::requireNonNegative(p.history_s, "history_s");
  detail::requireNonNegative(p.forget_after_s, "forget_after_s");
  detail::requireNonNegative(p.log_every_s, "log_every_s");
  detail::requireNonNegative(p.pose_interval_s, "pose_interval_s");
  detail::requireNonNegative(p.restored_confirm_s, "restored_confirm_s");
}

struct FleetModel::Impl {
  FleetModelParams params;
  Logger logger;
  std::map<std::string, VehicleTrack> vehicles;
  MapTiles tiles;
  CoverageArea coverage;
  std::map<std::string, TileStaleRule> tile_rules;
  AlertBook book;
  detail::FleetRecorder recorder;
  detail::RestoredAlerts restored;
  detail::LivelinessBook liveliness;
  ModelCounters counters;
  std::map<std::string, StampNs> last_logged;
  StampNs last_tick_ns = 0;
  StampNs offline_hold_until_ns = 0;  ///< after a stall of the monitor itself

  Impl(const FleetModelParams& p, const Logger& l)
      : params(p),
        logger(l),
        book(p.recent_cleared),
        recorder(p.record, p.pose_interval_s),
        restored({p.restored_confirm_s, p.map_stale.window_s, p.forget_after_s}) {}

  /// Logs at most once per `key` every log_every_s.
  bool shouldLog(const std::string& key, StampNs now_ns) {
    auto [it, fresh] = last_logged.try_emplace(key, now_ns);
    if (!fresh && now_ns - it->second < fromSeconds(params.log_every_s)) return false;
    it->second = now_ns;
    return true;
  }

  /// Whether OFFLINE is held at this tick: the monitor itself stalled within after_s.
  bool holdOffline(StampNs now_ns);

  /// [s] how far the other vehicles' sensor time moved since `track`'s last report: the most any
  /// of them moved by its own stamps (their clocks may be offset: started apart, replayed behind).
  /// Only asked of a vehicle silent for after_s.
  double fleetLag(const VehicleTrack& track) const {
    double lag_s = 0.0;
    for (const auto& [id, other] : vehicles) {
      if (&other == &track) continue;
      lag_s = std::max(lag_s, other.offline.advanceSince(track.offline.lastReportNs()));
    }
    return lag_s;
  }

  void malformed(const std::string& kind, const std::string& reason, const std::string& id,
                 StampNs now_ns) {
    ++counters.malformed;
    const std::uint64_t n = ++counters.malformed_by_reason[reason];
    if (shouldLog("malformed/" + reason + "/" + id, now_ns)) {
      logger.warn("dropped a malformed {} sample ({}) from vehicle '{}': {} of this reason so far",
                  kind, reason, checkVehicleId(id).empty() ? id : "?", n);
    }
  }

  VehicleTrack& trackOf(const std::string& id, StampNs now_ns) {
    auto it = vehicles.find(id);
    if (it != vehicles.end()) return it->second;
    if (!isConventionalId(id)) {
      ++counters.nonconforming_ids;
      logger.info("vehicle id '{}' is not of the IGVnn form: accepted", id);
    }
    logger.info("vehicle {} seen", id);
    recorder.event(FleetEventKind::kSeen, id, "first report", now_ns);
    return vehicles.try_emplace(id, id, params).first->second;
  }

  /// False (counted, logged) for a sample of a second live writer of the same id.
  bool accept(VehicleTrack& track, std::uint64_t writer, StampNs now_ns) {
    if (track.acceptWriter(writer, now_ns, params.offline.after_s)) return true;
    ++track.duplicate_samples;
    ++counters.duplicate_samples;
    if (shouldLog("duplicate/" + track.id, now_ns)) {
      logger.warn(
          "vehicle id {} published by two writers ({:016x} and {:016x}): keeping the first, "
          "{} samples of the other dropped",
          track.id, track.writer, writer, track.duplicate_samples);
    }
    return false;
  }

  /// The track a report may update, or nullptr when it is malformed (`bad` says why) or comes
  /// from a second writer of the vehicle's id.
  VehicleTrack* admit(const char* kind, const std::string& bad, const std::string& id,
                      std::uint64_t writer, StampNs now_ns) {
    if (!bad.empty()) {
      malformed(kind, bad, id, now_ns);
      return nullptr;
    }
    auto& track = trackOf(id, now_ns);
    return accept(track, writer, now_ns) ? &track : nullptr;
  }

  /// True when the outcome raised or cleared an alert.
  bool emit(std::vector<Alert>& out, AlertKind kind, const std::string& vehicle_id,
            const std::string& tile_id, const RuleOutcome& outcome, StampNs now_ns) {
    if (outcome.event == LatchEvent::kNone) return false;
    auto alert = book.apply(kind, vehicle_id, tile_id, outcome, now_ns);
    if (!alert) return false;
    if (alert->active) {
      logger.warn("raised {}: {} (value {:.3f})", alert->alert_id, alert->message, alert->value);
    } else {
      logger.info("cleared {} after {:.1f} s: {}", alert->alert_id,
                  toSeconds(alert->cleared_ns - alert->raised_ns), alert->message);
    }
    recorder.alert(*alert);
    out.push_back(std::move(*alert));
    return true;
  }

  /// A report of the track's vehicle (a pose or a health, stamped `stamp_ns`): OFFLINE cleared (an
  /// ONLINE event), restored alerts settled.
  void onReport(std::vector<Alert>& out, VehicleTrack& track, StampNs now_ns, StampNs stamp_ns,
                bool is_pose) {
    const auto outcome = track.offline.onReport(now_ns, stamp_ns, is_pose);
    if (emit(out, AlertKind::kOffline, track.id, "", outcome, now_ns)) {
      recorder.event(FleetEventKind::kOnline, track.id, outcome.message, now_ns);
    }
    if (restored.empty()) return;
    for (const auto& c : restored.onReport(track.id, now_ns)) {
      if (emit(out, c.kind, c.vehicle_id, c.tile_id, c.outcome, now_ns) &&
          c.kind == AlertKind::kOffline) {
        recorder.event(FleetEventKind::kOnline, track.id, c.outcome.message, now_ns);
      }
    }
  }

  void onEvidence(std::vector<Alert>& out, const std::string& vehicle_id,
                  const TileEvidence& evidence, StampNs now_ns) {
    auto it = tile_rules.try_emplace(evidence.tile_id, params.map_stale).first;
    emit(out, AlertKind::kMapStale, "", evidence.tile_id,
         it->second.onEvidence(vehicle_id, evidence, now_ns), now_ns);
  }

  void pushHistory(VehicleTrack& track, const HealthReport& h, StampNs now_ns) {
    track.history.push_back({now_ns, h.map_check_offset_m, h.prior_inlier_ratio});
    while (!track.history.empty() &&
           now_ns - track.history.front().at_ns > fromSeconds(params.history_s)) {
      track.history.pop_front();
    }
  }

  void forgetVehicle(std::vector<Alert>& out, const std::string& id, StampNs now_ns) {
    RuleOutcome gone;
    gone.event = LatchEvent::kCleared;
    gone.message = "cleared: vehicle forgotten after a long silence";
    for (auto kind : {AlertKind::kDrift, AlertKind::kMapStale, AlertKind::kOffline,
                      AlertKind::kSensorFault, AlertKind::kOutOfMap}) {
      emit(out, kind, id, "", gone, now_ns);
    }
    logger.info("vehicle {} forgotten (silent for {:.0f} s)", id, params.forget_after_s);
    recorder.event(FleetEventKind::kForgotten, id, "silent for a long time", now_ns);
    const auto it = vehicles.find(id);
    if (it != vehicles.end()) liveliness.forget(it->second);
    vehicles.erase(id);
  }

  VehicleView view(const VehicleTrack& t) const;
};

FleetModel::FleetModel(const FleetModelParams& params, const Logger& logger)
    : impl_(std::make_unique<Impl>(params, logger)) {
  validate(params);
}

FleetModel::~FleetModel() = default;

std::vector<Alert> FleetModel::onPose(const PoseReport& pose, StampNs now_ns) {
  ++impl_->counters.poses;
  std::vector<Alert> out;
  auto* admitted = impl_->admit("pose", checkPose(pose), pose.vehicle_id, pose.writer, now_ns);
  if (admitted == nullptr) return out;
  auto& track = *admitted;
  const auto& id = track.id;
  impl_->liveliness.link(track.pose_endpoint, pose.endpoint);
  impl_->onReport(out, track, now_ns, pose.stamp_ns, true);
  impl_->emit(out, AlertKind::kDrift, id, "", track.drift.onPose(pose, now_ns), now_ns);
  impl_->emit(out, AlertKind::kOutOfMap, id, "",
              track.out_of_map.onPose(pose, impl_->coverage, now_ns), now_ns);
  impl_->recorder.state(track, pose.state, now_ns);
  impl_->recorder.pose(track, pose, now_ns);
  track.pose = pose;
  track.last_pose_ns = now_ns;
  ++track.poses;
  return out;
}

std::vector<Alert> FleetModel::onHealth(const HealthReport& health, StampNs now_ns) {
  ++impl_->counters.healths;
  std::vector<Alert> out;
  auto* admitted =
      impl_->admit("health", checkHealth(health), health.vehicle_id, health.writer, now_ns);
  if (admitted == nullptr) return out;
  auto& track = *admitted;
  const auto& id = track.id;
  impl_->liveliness.link(track.health_endpoint, health.endpoint);
  impl_->onReport(out, track, now_ns, health.stamp_ns, false);
  impl_->emit(out, AlertKind::kDrift, id, "", track.drift.onHealth(health, now_ns), now_ns);
  impl_->emit(out, AlertKind::kSensorFault, id, "", track.sensor_fault.onHealth(health, now_ns),
              now_ns);
  impl_->emit(out, AlertKind::kMapStale, id, "",
              track.outdated_tile.onHealth(health, impl_->tiles, now_ns), now_ns);
  for (const auto& evidence : health.change_evidence) {
    if (!checkVehicleId(evidence.tile_id).empty()) continue;
    impl_->onEvidence(out, id, evidence, now_ns);
  }
  if (track.poses == 0) impl_->recorder.state(track, health.state, now_ns);
  impl_->pushHistory(track, health, now_ns);
  track.health = health;
  track.last_health_ns = now_ns;
  ++track.healths;
  return out;
}

std::vector<Alert> FleetModel::onManifest(const MapTiles& manifest, StampNs now_ns) {
  ++impl_->counters.manifests;
  std::vector<Alert> out;
  MapTiles next = manifest;
  std::sort(next.tiles.begin(), next.tiles.end(),
            [](const MapTile& a, const MapTile& b) { return a.name < b.name; });
  for (const auto& tile : next.tiles) {
    const auto old =
        std::lower_bound(impl_->tiles.tiles.begin(), impl_->tiles.tiles.end(), tile.name,
                         [](const MapTile& t, const std::string& name) { return t.name < name; });
    const bool rose =
        old != impl_->tiles.tiles.end() && old->name == tile.name && tile.version > old->version;
    auto rule = impl_->tile_rules.find(tile.name);
    if (rose && rule != impl_->tile_rules.end()) {
      impl_->emit(out, AlertKind::kMapStale, "", tile.name, rule->second.onNewVersion(now_ns),
                  now_ns);
    }
  }
  impl_->coverage = CoverageArea(next.tiles);
  impl_->logger.info("manifest {} version {}: {} tiles, coverage {:.0f} m^2 in {} polygon(s)",
                     next.map_id, next.manifest_version, next.tiles.size(), impl_->coverage.area(),
                     impl_->coverage.polygons().size());
  impl_->tiles = std::move(next);
  return out;
}

std::vector<Alert> FleetModel::onLiveliness(const LivelinessReport& change, StampNs) {
  // No alert here: the rule reads the new liveliness at the next tick.
  if (const auto moved = impl_->liveliness.onChange(change, impl_->vehicles)) {
    impl_->logger.info("vehicle {}: DDS liveliness {}", moved->vehicle_id,
                       toString(moved->liveliness));
  }
  return {};
}

bool FleetModel::Impl::holdOffline(StampNs now_ns) {
  const StampNs gap = last_tick_ns == 0 ? 0 : now_ns - last_tick_ns;
  last_tick_ns = now_ns;
  if (gap > fromSeconds(params.offline.stall_gap_s)) {
    offline_hold_until_ns = now_ns + fromSeconds(params.offline.after_s);
    ++counters.stalls;
    logger.warn(
        "the monitor did not run for {:.2f} s (tick gap; limit {:.2f} s): no OFFLINE is raised "
        "for {:.1f} s while the queued samples arrive",
        toSeconds(gap), params.offline.stall_gap_s, params.offline.after_s);
  }
  return now_ns < offline_hold_until_ns;
}

std::vector<Alert> FleetModel::tick(StampNs now_ns) {
  std::vector<Alert> out;
  std::vector<std::string> forgotten;
  const bool hold = impl_->holdOffline(now_ns);
  const double after_s = impl_->params.offline.after_s;
  for (auto& [id, track] : impl_->vehicles) {
    const double lag_s = track.offline.silentS(now_ns) > after_s ? impl_->fleetLag(track) : 0.0;
    const auto offline =
        hold ? RuleOutcome{} : track.offline.tick(now_ns, lag_s, impl_->liveliness.of(track));
    if (impl_->emit(out, AlertKind::kOffline, id, "", offline, now_ns)) {
      impl_->recorder.event(FleetEventKind::kOffline, id, offline.message, now_ns);
    }
    if (now_ns - track.offline.lastReportNs() > fromSeconds(impl_->params.forget_after_s)) {
      forgotten.push_back(id);
    }
  }
  for (const auto& id : forgotten) impl_->forgetVehicle(out, id, now_ns);
  if (!impl_->restored.empty()) {
    for (const auto& c : impl_->restored.tick(impl_->book, now_ns)) {
      impl_->emit(out, c.kind, c.vehicle_id, c.tile_id, c.outcome, now_ns);
    }
  }
  return out;
}

void FleetModel::restoreAlerts(const AlertHistory& history, StampNs now_ns) {
  impl_->book.restore(history);
  impl_->restored.restore(impl_->book.active(), now_ns);
}

FleetRecord FleetModel::takeRecord() { return impl_->recorder.take(); }

const ModelCounters& FleetModel::counters() const { return impl_->counters; }
const CoverageArea& FleetModel::coverage() const { return impl_->coverage; }
const AlertBook& FleetModel::alerts() const { return impl_->book; }

VehicleView FleetModel::Impl::view(const VehicleTrack& t) const {
  VehicleView v;
  v.vehicle_id = t.id;
  v.online = t.offline.online();
  v.liveliness = liveliness.of(t);
  v.last_pose_ns = t.last_pose_ns;
  v.last_health_ns = t.last_health_ns;
  v.last_report_ns = t.offline.lastReportNs();
  v.poses = t.poses;
  v.healths = t.healths;
  v.duplicate_samples = t.duplicate_samples;
  if (t.pose) {
    v.has_pose = true;
    v.x_m = t.pose->p_map_imu[0];
    v.y_m = t.pose->p_map_imu[1];
    v.z_m = t.pose->p_map_imu[2];
    v.yaw_rad = yawOf(t.pose->q_map_imu);
    v.speed_mps = std::hypot(t.pose->v_map[0], t.pose->v_map[1]);
    v.state = static_cast<VehicleState>(t.pose->state);
    v.mode = t.pose->mode;
  }
  if (t.health) {
    v.has_health = true;
    v.health = *t.health;
    v.health.tiles_in_use.clear();
    v.health.change_evidence.clear();
    if (t.last_health_ns >= t.last_pose_ns) v.state = static_cast<VehicleState>(t.health->state);
  }
  v.history.assign(t.history.begin(), t.history.end());
  return v;
}

FleetSnapshot FleetModel::snapshot(StampNs now_ns) const {
  FleetSnapshot s;
  s.stamp_ns = now_ns;
  s.map_id = impl_->tiles.map_id;
  s.manifest_version = impl_->tiles.manifest_version;
  s.tile_size_m = impl_->tiles.tile_size_m;
  s.active_alerts = impl_->book.active();
  s.recent_cleared.assign(impl_->book.recentCleared().begin(), impl_->book.recentCleared().end());
  s.counters = impl_->counters;
  std::map<std::string, int> outdated_users;
  for (const auto& [id, track] : impl_->vehicles) {
    VehicleView v = impl_->view(track);
    for (const auto& alert : s.active_alerts) {
      if (alert.vehicle_id == id) v.alerts.push_back(alert.kind);
      if (alert.vehicle_id == id && alert.kind == AlertKind::kMapStale) {
        ++outdated_users[alert.tile_id];
      }
    }
    s.vehicles.push_back(std::move(v));
  }
  for (const auto& tile : impl_->tiles.tiles) {
    TileView view;
    view.tile = tile;
    const auto rule = impl_->tile_rules.find(tile.name);
    if (rule != impl_->tile_rules.end()) {
      view.stale = rule->second.active();
      view.stale_share = rule->second.staleShare();
      view.vehicles_reporting = rule->second.vehiclesReporting();
      const auto& tally = rule->second.tally();
      view.evidence_reports = tally.reports;
      view.stale_reports = tally.stale_reports;
      view.max_share = tally.max_share;
      view.vehicles_seen = static_cast<int>(tally.vehicles.size());
    }
    view.vehicles_outdated = outdated_users[tile.name];
    s.tiles.push_back(std::move(view));
  }
  return s;
}

std::size_t FleetSnapshot::vehiclesOnline() const {
  return static_cast<std::size_t>(std::count_if(vehicles.begin(), vehicles.end(),
                                                [](const VehicleView& v) { return v.online; }));
}

}  // namespace duloc::monitor
