// Fetch state machine of the tile client: which tiles are wanted, when requests go out, time
// out and are retried, and how manifests and replies change the held set (see tile_client.hpp).
#include <algorithm>
#include <deque>
#include <utility>

#include "tile_client_impl.hpp"

namespace duloc::tile_client {

void TileClient::Impl::onCatalog(map_tiles::TileCatalog fresh) {
  std::lock_guard<std::mutex> lock(mutex);
  const std::string expected = config.map_id.empty() && catalog ? catalog->map_id : config.map_id;
  if (!expected.empty() && fresh.map_id != expected) {
    logger.error("manifest of map '{}' ignored: this client follows map '{}'", fresh.map_id,
                 expected);
    return;
  }
  const bool new_server = catalog && catalog->server_id != fresh.server_id;
  catalog = std::move(fresh);
  catalog_from_fallback = false;
  stats.manifests++;
  stats.manifest_version = catalog->manifest_version;
  stats.server_id = catalog->server_id;
  for (const auto& tile : held.all()) {
    const auto* entry = catalog->find(tile->name);
    const bool stale =
        entry == nullptr || entry->version != tile->version || entry->sha256 != tile->sha256;
    if (stale && outdated.insert(tile->name).second) stats.outdated_seen++;
    if (!stale) outdated.erase(tile->name);
  }
  resting.clear();
  if (new_server) {
    // A restarted server never saw our in-flight requests: ask again at once.
    for (auto& [name, fetch] : fetches) {
      fetch.in_flight = false;
      fetch.next_send = Clock::now();
    }
  }
  kick = true;
  logger.info("manifest of map '{}' version {} from {}: {} tiles, {} held outdated",
              catalog->map_id, catalog->manifest_version,
              catalog->server_id.empty() ? "local directory" : catalog->server_id,
              catalog->tiles.size(), outdated.size());
  wanted_dirty = true;
  cv.notify_all();
}

void TileClient::Impl::retryLaterLocked(const std::string& name, Fetch& fetch,
                                        Clock::time_point now, bool at_once) {
  fetch.in_flight = false;
  if (fetch.attempt >= config.retry.max_attempts) {
    failLocked(name, now);
    return;
  }
  fetch.next_send = at_once ? now : now + seconds(backoffDelay(config.retry, fetch.attempt, rng));
  if (at_once) {
    kick = true;
    cv.notify_all();
  }
}

void TileClient::Impl::failLocked(const std::string& name, Clock::time_point now) {
  stats.failed_fetches++;
  const auto it = fetches.find(name);
  if (it != fetches.end()) {
    for (const auto id : it->second.request_ids) request_tile.erase(id);
    fetches.erase(it);
  }
  logger.warn("tile {} not fetched from {}{}", name, transport->describe(),
              fallback ? ": trying the fallback directory" : "");
  if (fallback) {
    fallback_queue.push_back(name);
  } else {
    resting[name] = now + seconds(config.retry.failed_rest_s);
  }
}

void TileClient::Impl::onResponse(TileResponse response) {
  // On the transport's thread (Fast DDS's receive thread): only queue it, so hashing and
  // decoding never hold up the reception of the next chunks.
  std::lock_guard<std::mutex> lock(mutex);
  inbox.emplace_back(std::move(response), Clock::now());
  kick = true;
  cv.notify_all();
}

void TileClient::Impl::handleResponse(TileResponse response, Clock::time_point arrived) {
  std::optional<map_tiles::TileCatalogEntry> listed;
  std::string map_id;
  const std::string name = response.name;
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto rt = request_tile.find(response.request_id);
    const auto ft =
        rt == request_tile.end() || rt->second != name ? fetches.end() : fetches.find(name);
    if (ft == fetches.end()) {
      stats.stale_replies++;
      return;
    }
    const auto now = Clock::now();
    switch (response.status) {
      case ReplyStatus::kOk:
        break;
      case ReplyStatus::kNotFound:
      case ReplyStatus::kBadRequest:
        (response.status == ReplyStatus::kNotFound ? stats.not_found : stats.bad_request)++;
        logger.warn("tile {}: {} ({})", name, toString(response.status), response.message);
        for (const auto id : ft->second.request_ids) request_tile.erase(id);
        fetches.erase(ft);
        resting[name] = now + seconds(config.retry.failed_rest_s);
        kick = true;
        cv.notify_all();
        return;
      case ReplyStatus::kUnavailable:
        stats.unavailable++;
        logger.warn("tile {}: unavailable ({})", name, response.message);
        retryLaterLocked(name, ft->second, now, false);
        return;
    }
    if (catalog) {
      if (const auto* entry = catalog->find(name)) listed = *entry;
    }
    map_id = mapIdLocked();
    if (response.source == "dds" && catalog) response.source = "dds:" + catalog->server_id;
  }
  VerifyResult result =
      verifyResponse(std::move(response), listed ? &*listed : nullptr, map_id, verifyOptions());
  std::lock_guard<std::mutex> lock(mutex);
  const auto ft = fetches.find(name);
  if (ft == fetches.end()) {
    stats.stale_replies++;
    return;
  }
  if (result.failure != VerifyFailure::kNone) {
    (result.failure == VerifyFailure::kHashMismatch ? stats.hash_mismatches
                                                    : stats.decode_failures)++;
    logger.warn("rejected: {}; fetching again", result.message);
    retryLaterLocked(name, ft->second, Clock::now(), true);
    return;
  }
  const auto first_sent = ft->second.first_sent;
  for (const auto id : ft->second.request_ids) request_tile.erase(id);
  fetches.erase(ft);
  insertLocked(std::move(result.tile), first_sent, arrived);
}

void TileClient::Impl::insertLocked(std::shared_ptr<const HeldTile> tile,
                                    Clock::time_point first_sent, Clock::time_point arrived) {
  const std::string name = tile->name;
  const auto* entry = catalog ? catalog->find(name) : nullptr;
  if (entry != nullptr && entry->version == tile->version && entry->sha256 == tile->sha256) {
    outdated.erase(name);
  } else if (catalog) {
    outdated.insert(name);
  }
  held.put(std::move(tile));
  stats.tiles_loaded++;
  if (first_sent != Clock::time_point{}) {
    const auto ms = [](Clock::duration d) {
      return std::chrono::duration<double, std::milli>(d).count();
    };
    latencies_ms.push_back(ms(arrived - first_sent));
    ready_latencies_ms.push_back(ms(Clock::now() - first_sent));
    if (latencies_ms.size() > 100000) {
      latencies_ms.erase(latencies_ms.begin());
      ready_latencies_ms.erase(ready_latencies_ms.begin());
    }
  }
  stats.evictions += held.evict(config.memory_budget_bytes, wanted_set).size();
  kick = true;  // a request slot is free
  cv.notify_all();
}

void TileClient::Impl::recomputeWantedLocked() {
  wanted.clear();
  if (catalog && have_position) {
    const Selection selection =
        selectTiles(*catalog, p_map.x(), p_map.y(), v_map.x(), v_map.y(), config.selection);
    std::uint64_t estimate = 0;
    for (const auto* list : {&selection.near, &selection.prefetch}) {
      for (const auto& name : *list) {
        const auto tile = held.peek(name);
        const auto* entry = catalog->find(name);
        const std::uint64_t cost = tile ? tile->memoryBytes() : (entry ? entry->size_bytes * 2 : 0);
        if (estimate + cost > config.memory_budget_bytes) break;  // nearest first: drop the far
        estimate += cost;
        wanted.push_back(name);
      }
    }
  }
  for (const auto& name : explicit_wanted) {
    if (std::find(wanted.begin(), wanted.end(), name) == wanted.end()) wanted.push_back(name);
  }
  wanted_set = {wanted.begin(), wanted.end()};
  stats.wanted_tiles = wanted.size();
  wanted_dirty = false;
  cv.notify_all();
}

void TileClient::Impl::scheduleLocked(Clock::time_point now) {
  for (auto it = fetches.begin(); it != fetches.end();) {
    if (wanted_set.count(it->first) > 0) {
      ++it;
      continue;
    }
    for (const auto id : it->second.request_ids) request_tile.erase(id);
    it = fetches.erase(it);
  }
  for (const auto& name : wanted) {
    if (!needsLoadLocked(name) || fetches.count(name) > 0) continue;
    if (const auto rest = resting.find(name); rest != resting.end()) {
      if (now < rest->second) continue;
      resting.erase(rest);
    }
    Fetch fetch;
    const auto* entry = catalog ? catalog->find(name) : nullptr;
    fetch.version = entry ? entry->version : 0;
    fetch.next_send = now;
    fetches.emplace(name, std::move(fetch));
  }
  for (auto& [name, fetch] : fetches) {
    if (fetch.in_flight &&
        now - fetch.sent > seconds(attemptTimeout(config.retry, fetch.attempt))) {
      stats.timeouts++;
      retryLaterLocked(name, fetch, now, false);
    }
  }
}

void TileClient::Impl::sendLocked(Clock::time_point now) {
  // Without a manifest there is no version or hash to ask for and check against: wait for one
  // (or for the fallback directory's, after manifest_timeout_s).
  if (!catalog) return;
  std::size_t in_flight = 0;
  for (const auto& [name, fetch] : fetches) in_flight += fetch.in_flight ? 1 : 0;
  const bool ready = transport->ready();
  const std::string map_id = mapIdLocked();
  for (const auto& name : wanted) {
    if (in_flight >= config.max_in_flight) break;
    const auto it = fetches.find(name);
    if (it == fetches.end() || it->second.in_flight || now < it->second.next_send) continue;
    Fetch& fetch = it->second;
    if (!ready && catalog_from_fallback) {
      failLocked(name, now);  // no server has ever answered: straight to the directory
      continue;
    }
    if (!ready) {
      // No server to ask: after a whole attempt's time of waiting, count it as a lost attempt so
      // the fetch times out (and falls back) instead of waiting forever.
      if (now - fetch.next_send > seconds(config.retry.attempt_timeout_s)) {
        fetch.attempt++;
        stats.timeouts++;
        retryLaterLocked(name, fetch, now, false);
      }
      continue;
    }
    const std::uint64_t id = next_request_id++;
    fetch.request_ids.push_back(id);
    request_tile[id] = name;
    if (fetch.attempt++ > 0) stats.retries++;
    if (fetch.first_sent == Clock::time_point{}) fetch.first_sent = now;
    fetch.in_flight = true;
    fetch.sent = now;
    if (transport->send(id, map_id, name, fetch.version)) stats.requests_sent++;
    in_flight++;
  }
}

void TileClient::Impl::runFallback(std::vector<std::string> names) {
  for (const auto& name : names) {
    std::optional<map_tiles::TileCatalogEntry> listed;
    std::string map_id;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (catalog) {
        if (const auto* entry = catalog->find(name)) listed = *entry;
      }
      map_id = mapIdLocked();
    }
    TileResponse response = fallback->answer(0, map_id, name, 0);
    const auto status = response.status;
    VerifyResult result;
    if (status == ReplyStatus::kOk) {
      result =
          verifyResponse(std::move(response), listed ? &*listed : nullptr, map_id, verifyOptions());
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (status == ReplyStatus::kOk && result.failure == VerifyFailure::kNone) {
      stats.fallback_loads++;
      logger.info("tile {} v{} from the fallback directory", name, result.tile->version);
      insertLocked(std::move(result.tile), Clock::time_point{}, Clock::time_point{});
    } else {
      resting[name] = Clock::now() + seconds(config.retry.failed_rest_s);
    }
  }
}

void TileClient::Impl::tick() {
  std::deque<std::pair<TileResponse, Clock::time_point>> arrived;
  {
    std::lock_guard<std::mutex> lock(mutex);
    arrived.swap(inbox);
  }
  for (auto& [response, at] : arrived) handleResponse(std::move(response), at);
  std::vector<std::string> fallback_names;
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto now = Clock::now();
    if (!catalog && fallback && now - started > seconds(config.manifest_timeout_s)) {
      logger.warn("no manifest from {} within {:.1f} s: using the fallback directory's",
                  transport->describe(), config.manifest_timeout_s);
      auto local = fallback->catalog();
      catalog = std::move(local);
      catalog_from_fallback = true;
      stats.manifests++;
      stats.manifest_version = catalog->manifest_version;
      wanted_dirty = true;
    }
    if (wanted_dirty) recomputeWantedLocked();
    scheduleLocked(now);
    sendLocked(now);
    fallback_names.swap(fallback_queue);
  }
  if (!fallback_names.empty()) runFallback(std::move(fallback_names));
}

bool TileClient::Impl::allLoadedLocked() const {
  if (!catalog || wanted_dirty) return false;
  for (const auto& name : wanted) {
    if (needsLoadLocked(name)) return false;
  }
  return true;
}

}  // namespace duloc::tile_client
