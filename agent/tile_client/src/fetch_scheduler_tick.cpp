// FetchScheduler: which tiles are wanted and when requests go out, time out, are retried or
// given up (see fetch_scheduler.hpp).
#include <algorithm>
#include <utility>

#include "duloc/tile_client/fetch_scheduler.hpp"

namespace duloc::tile_client {

FetchWork FetchScheduler::tick(SchedulerTime now, bool transport_ready) {
  FetchWork work;
  if (!catalog_ && has_fallback_ && now - started_ > secondsOf(config_.manifest_timeout_s)) {
    logger_.warn("no manifest from {} within {:.1f} s: using the fallback directory's",
                 transport_name_, config_.manifest_timeout_s);
    work.read_fallback_catalog = true;
    return work;  // the next tick schedules against it
  }
  if (wanted_dirty_) recomputeWanted();
  dropUnwanted();
  startWanted(now);
  expireAttempts(now);
  sendDue(now, transport_ready, work);
  for (auto& name : fallback_queue_) {
    TileCheck check;
    check.listed = listed(name);
    check.map_id = mapId();
    at_fallback_.insert(name);
    check.response.name = std::move(name);
    work.fallback.push_back(std::move(check));
  }
  fallback_queue_.clear();
  return work;
}

void FetchScheduler::sent(bool accepted) {
  if (accepted) stats_.requests_sent++;
}

void FetchScheduler::recomputeWanted() {
  wanted_.clear();
  if (catalog_ && have_position_) {
    const Selection selection =
        selectTiles(*catalog_, p_map_.x(), p_map_.y(), v_map_.x(), v_map_.y(), config_.selection);
    std::uint64_t estimate = 0;
    for (const auto* list : {&selection.near, &selection.prefetch}) {
      for (const auto& name : *list) {
        const auto tile = held_.peek(name);
        const auto* entry = catalog_->find(name);
        const std::uint64_t cost = tile ? tile->memoryBytes() : (entry ? entry->size_bytes * 2 : 0);
        if (estimate + cost > config_.memory_budget_bytes) break;  // nearest first: drop the far
        estimate += cost;
        wanted_.push_back(name);
      }
    }
  }
  for (const auto& name : explicit_wanted_) {
    if (std::find(wanted_.begin(), wanted_.end(), name) == wanted_.end()) wanted_.push_back(name);
  }
  wanted_set_ = {wanted_.begin(), wanted_.end()};
  stats_.wanted_tiles = wanted_.size();
  wanted_dirty_ = false;
}

void FetchScheduler::dropUnwanted() {
  for (auto it = fetches_.begin(); it != fetches_.end();) {
    it = wanted_set_.count(it->first) > 0 ? std::next(it) : endFetch(it);
  }
}

void FetchScheduler::startWanted(SchedulerTime now) {
  for (const auto& name : wanted_) {
    if (!needsLoad(name) || fetches_.count(name) > 0 || at_fallback_.count(name) > 0) continue;
    if (const auto rest = resting_.find(name); rest != resting_.end()) {
      if (now < rest->second) continue;
      resting_.erase(rest);
    }
    Fetch fetch;
    const auto* entry = catalog_ ? catalog_->find(name) : nullptr;
    fetch.version = entry ? entry->version : 0;
    fetch.next_send = now;
    fetches_.emplace(name, std::move(fetch));
  }
}

void FetchScheduler::expireAttempts(SchedulerTime now) {
  // Collected first: a fetch out of attempts ends, which would pull the map from under a loop.
  std::vector<std::string> expired;
  for (const auto& [name, fetch] : fetches_) {
    if (fetch.in_flight &&
        now - fetch.sent > secondsOf(attemptTimeout(config_.retry, fetch.attempt))) {
      expired.push_back(name);
    }
  }
  for (const auto& name : expired) {
    stats_.timeouts++;
    retryLater(fetches_.find(name), now, false);
  }
}

void FetchScheduler::sendDue(SchedulerTime now, bool transport_ready, FetchWork& work) {
  // Without a manifest there is no version or hash to ask for and check against: wait for one
  // (or for the fallback directory's, after manifest_timeout_s).
  if (!catalog_) return;
  std::size_t in_flight = static_cast<std::size_t>(std::count_if(
      fetches_.begin(), fetches_.end(), [](const auto& entry) { return entry.second.in_flight; }));
  for (const auto& name : wanted_) {
    if (in_flight >= config_.max_in_flight) break;
    const auto it = fetches_.find(name);
    if (it == fetches_.end() || it->second.in_flight || now < it->second.next_send) continue;
    Fetch& fetch = it->second;
    if (!transport_ready && catalog_from_fallback_) {
      fail(it, now);  // no server has ever answered: straight to the directory
      continue;
    }
    if (!transport_ready) {
      // No server to ask: after a whole attempt's time of waiting, count it as a lost attempt so
      // the fetch times out (and falls back) instead of waiting forever.
      if (now - fetch.next_send > secondsOf(config_.retry.attempt_timeout_s)) {
        fetch.attempt++;
        stats_.timeouts++;
        retryLater(it, now, false);
      }
      continue;
    }
    const std::uint64_t id = next_request_id_++;
    fetch.request_ids.push_back(id);
    request_tile_[id] = name;
    if (fetch.attempt++ > 0) stats_.retries++;
    if (fetch.first_sent == SchedulerTime{}) fetch.first_sent = now;
    fetch.in_flight = true;
    fetch.sent = now;
    work.requests.push_back({id, mapId(), name, fetch.version});
    in_flight++;
  }
}

FetchScheduler::FetchMap::iterator FetchScheduler::endFetch(FetchMap::iterator it) {
  for (const auto id : it->second.request_ids) request_tile_.erase(id);
  return fetches_.erase(it);
}

void FetchScheduler::retryLater(FetchMap::iterator it, SchedulerTime now, bool at_once) {
  Fetch& fetch = it->second;
  fetch.in_flight = false;
  if (fetch.attempt >= config_.retry.max_attempts) {
    fail(it, now);
    return;
  }
  fetch.next_send =
      at_once ? now : now + secondsOf(backoffDelay(config_.retry, fetch.attempt, rng_));
}

void FetchScheduler::fail(FetchMap::iterator it, SchedulerTime now) {
  const std::string name = it->first;  // a copy: the entry goes now
  stats_.failed_fetches++;
  endFetch(it);
  logger_.warn("tile {} not fetched from {}{}", name, transport_name_,
               has_fallback_ ? ": trying the fallback directory" : "");
  if (has_fallback_) {
    fallback_queue_.push_back(name);
  } else {
    resting_[name] = now + secondsOf(config_.retry.failed_rest_s);
  }
}

}  // namespace duloc::tile_client
