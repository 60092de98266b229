// FetchScheduler: manifests, replies and what is held (see fetch_scheduler.hpp); the timing of
// requests is in fetch_scheduler_tick.cpp.
#include "duloc/tile_client/fetch_scheduler.hpp"

#include <algorithm>
#include <utility>

namespace duloc::tile_client {

namespace {
double millisecondsBetween(SchedulerTime from, SchedulerTime to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}
}  // namespace

FetchScheduler::FetchScheduler(const TileClientConfig& config, bool has_fallback,
                               std::uint64_t random_seed, SchedulerTime started,
                               std::string transport_name, const Logger& logger)
    : config_(config),
      has_fallback_(has_fallback),
      rng_(random_seed),
      started_(started),
      transport_name_(std::move(transport_name)),
      logger_(logger) {
  validate(config_);
}

void FetchScheduler::setPosition(const Eigen::Vector3d& p_map, const Eigen::Vector3d& v_map) {
  p_map_ = p_map;
  v_map_ = v_map;
  have_position_ = true;
  wanted_dirty_ = true;
}

void FetchScheduler::want(const std::vector<std::string>& names) {
  explicit_wanted_ = names;
  wanted_dirty_ = true;
}

bool FetchScheduler::onCatalog(map_tiles::TileCatalog fresh, SchedulerTime now) {
  const std::string expected =
      config_.map_id.empty() && catalog_ ? catalog_->map_id : config_.map_id;
  if (!expected.empty() && fresh.map_id != expected) {
    logger_.error("manifest of map '{}' ignored: this client follows map '{}'", fresh.map_id,
                  expected);
    return false;
  }
  const bool new_server = catalog_ && catalog_->server_id != fresh.server_id;
  catalog_ = std::move(fresh);
  catalog_from_fallback_ = false;
  stats_.manifests++;
  stats_.manifest_version = catalog_->manifest_version;
  stats_.server_id = catalog_->server_id;
  markOutdated();
  resting_.clear();
  if (new_server) {
    // A restarted server never saw the requests in flight: ask again at once.
    for (auto& [name, fetch] : fetches_) {
      fetch.in_flight = false;
      fetch.next_send = now;
    }
  }
  logger_.info("manifest of map '{}' version {} from {}: {} tiles, {} held outdated",
               catalog_->map_id, catalog_->manifest_version,
               catalog_->server_id.empty() ? "local directory" : catalog_->server_id,
               catalog_->tiles.size(), outdated_.size());
  wanted_dirty_ = true;
  return true;
}

void FetchScheduler::useFallbackCatalog(map_tiles::TileCatalog local) {
  catalog_ = std::move(local);
  catalog_from_fallback_ = true;
  stats_.manifests++;
  stats_.manifest_version = catalog_->manifest_version;
  markOutdated();
  wanted_dirty_ = true;
}

void FetchScheduler::markOutdated() {
  for (const auto& tile : held_.all()) {
    const auto* entry = catalog_->find(tile->name);
    const bool stale =
        entry == nullptr || entry->version != tile->version || entry->sha256 != tile->sha256;
    if (stale && outdated_.insert(tile->name).second) stats_.outdated_seen++;
    if (!stale) outdated_.erase(tile->name);
  }
}

std::optional<TileCheck> FetchScheduler::onReply(TileResponse response, SchedulerTime now) {
  const std::string name = response.name;
  const auto rt = request_tile_.find(response.request_id);
  const auto it =
      rt == request_tile_.end() || rt->second != name ? fetches_.end() : fetches_.find(name);
  if (it == fetches_.end()) {
    stats_.stale_replies++;
    return std::nullopt;
  }
  switch (response.status) {
    case ReplyStatus::kOk:
      break;
    case ReplyStatus::kNotFound:
    case ReplyStatus::kBadRequest:
      (response.status == ReplyStatus::kNotFound ? stats_.not_found : stats_.bad_request)++;
      logger_.warn("tile {}: {} ({})", name, toString(response.status), response.message);
      endFetch(it);
      resting_[name] = now + secondsOf(config_.retry.failed_rest_s);
      return std::nullopt;
    case ReplyStatus::kUnavailable:
      stats_.unavailable++;
      logger_.warn("tile {}: unavailable ({})", name, response.message);
      retryLater(it, now, false);
      return std::nullopt;
  }
  if (response.source == "dds" && catalog_) response.source = "dds:" + catalog_->server_id;
  return TileCheck{std::move(response), listed(name), mapId()};
}

void FetchScheduler::checked(const std::string& name, VerifyResult result, SchedulerTime arrived,
                             SchedulerTime now) {
  const auto it = fetches_.find(name);
  if (it == fetches_.end()) {  // no longer wanted, or answered meanwhile
    stats_.stale_replies++;
    return;
  }
  if (result.failure != VerifyFailure::kNone) {
    (result.failure == VerifyFailure::kHashMismatch ? stats_.hash_mismatches
                                                    : stats_.decode_failures)++;
    logger_.warn("rejected: {}; fetching again", result.message);
    retryLater(it, now, true);
    return;
  }
  const SchedulerTime first_sent = it->second.first_sent;
  endFetch(it);
  hold(std::move(result.tile), first_sent, arrived, now);
}

void FetchScheduler::fallbackRead(const std::string& name, std::optional<VerifyResult> result,
                                  SchedulerTime now) {
  at_fallback_.erase(name);
  if (result && result->failure == VerifyFailure::kNone) {
    stats_.fallback_loads++;
    logger_.info("tile {} v{} from the fallback directory", name, result->tile->version);
    hold(std::move(result->tile), SchedulerTime{}, SchedulerTime{}, now);
    return;
  }
  if (result) logger_.warn("fallback directory: {}", result->message);
  resting_[name] = now + secondsOf(config_.retry.failed_rest_s);
}

void FetchScheduler::hold(std::shared_ptr<const HeldTile> tile, SchedulerTime first_sent,
                          SchedulerTime arrived, SchedulerTime now) {
  const std::string name = tile->name;
  const auto* entry = catalog_ ? catalog_->find(name) : nullptr;
  if (entry != nullptr && entry->version == tile->version && entry->sha256 == tile->sha256) {
    outdated_.erase(name);
  } else if (catalog_) {
    outdated_.insert(name);
  }
  held_.put(std::move(tile));
  stats_.tiles_loaded++;
  if (first_sent != SchedulerTime{}) {
    constexpr std::size_t kMaxLatencies = 100000;
    latencies_ms_.push_back(millisecondsBetween(first_sent, arrived));
    ready_latencies_ms_.push_back(millisecondsBetween(first_sent, now));
    if (latencies_ms_.size() > kMaxLatencies) {
      latencies_ms_.erase(latencies_ms_.begin());
      ready_latencies_ms_.erase(ready_latencies_ms_.begin());
    }
  }
  stats_.evictions += held_.evict(config_.memory_budget_bytes, wanted_set_).size();
}

std::optional<map_tiles::TileCatalogEntry> FetchScheduler::listed(const std::string& name) const {
  if (!catalog_) return std::nullopt;
  const auto* entry = catalog_->find(name);
  return entry ? std::optional<map_tiles::TileCatalogEntry>(*entry) : std::nullopt;
}

bool FetchScheduler::needsLoad(const std::string& name) const {
  return !held_.peek(name) || outdated_.count(name) > 0;
}

std::shared_ptr<const HeldTile> FetchScheduler::tile(const std::string& name) {
  return held_.get(name);
}

std::vector<HeldTileInfo> FetchScheduler::heldVersions() const {
  std::vector<HeldTileInfo> out;
  for (const auto& tile : held_.all()) {
    out.push_back(
        {tile->name, tile->version, tile->sha256, tile->source, outdated_.count(tile->name) > 0});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

std::vector<std::string> FetchScheduler::missingTiles() const {
  std::vector<std::string> out;
  for (const auto& name : wanted_) {
    if (needsLoad(name)) out.push_back(name);
  }
  return out;
}

bool FetchScheduler::allLoaded() const {
  if (!catalog_ || wanted_dirty_) return false;
  return std::none_of(wanted_.begin(), wanted_.end(),
                      [this](const std::string& name) { return needsLoad(name); });
}

TileClientStats FetchScheduler::stats() const {
  TileClientStats out = stats_;
  out.held_tiles = held_.size();
  out.held_bytes = held_.bytes();
  return out;
}

}  // namespace duloc::tile_client
