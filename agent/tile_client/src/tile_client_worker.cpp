// The tile client's worker: ticks the FetchScheduler and does what it asks (send requests, check
// replies, read the fallback directory) with the lock released for the slow parts.
#include <utility>
#include <vector>

#include "tile_client_impl.hpp"

namespace duloc::tile_client {

void TileClient::Impl::onCatalog(map_tiles::TileCatalog fresh) {
  std::lock_guard<std::mutex> lock(mutex);
  scheduler->onCatalog(std::move(fresh), SchedulerClock::now());
  kick = true;
  cv.notify_all();
}

void TileClient::Impl::onResponse(TileResponse response) {
  // On the transport's thread (Fast DDS's receive thread): only queue it, so hashing and
  // decoding never hold up the reception of the next chunks.
  std::lock_guard<std::mutex> lock(mutex);
  inbox.emplace_back(std::move(response), SchedulerClock::now());
  kick = true;
  cv.notify_all();
}

void TileClient::Impl::run() {
  std::unique_lock<std::mutex> lock(mutex);
  while (!stopping) {
    lock.unlock();
    tick();
    lock.lock();
    cv.wait_for(lock, secondsOf(config.tick_s), [this] { return stopping || kick; });
    kick = false;
  }
}

void TileClient::Impl::tick() {
  handleReplies();
  std::vector<TileCheck> fallback_reads;
  {
    std::lock_guard<std::mutex> lock(mutex);
    FetchWork work = scheduler->tick(SchedulerClock::now(), transport->ready());
    if (work.read_fallback_catalog && fallback) {
      scheduler->useFallbackCatalog(fallback->catalog());
      work = scheduler->tick(SchedulerClock::now(), transport->ready());
    }
    // The transport never calls back inside send(), so sending under the lock is safe.
    for (const auto& request : work.requests) {
      scheduler->sent(
          transport->send(request.request_id, request.map_id, request.name, request.version));
    }
    fallback_reads = std::move(work.fallback);
    cv.notify_all();
  }
  if (!fallback_reads.empty()) readFallback(std::move(fallback_reads));
}

void TileClient::Impl::handleReplies() {
  std::deque<std::pair<TileResponse, SchedulerTime>> arrived;
  {
    std::lock_guard<std::mutex> lock(mutex);
    arrived.swap(inbox);
  }
  for (auto& [response, at] : arrived) {
    std::optional<TileCheck> check;
    {
      std::lock_guard<std::mutex> lock(mutex);
      check = scheduler->onReply(std::move(response), SchedulerClock::now());
      cv.notify_all();
    }
    if (!check) continue;
    const std::string name = check->response.name;
    VerifyResult result =
        verifyResponse(std::move(check->response), check->listed ? &*check->listed : nullptr,
                       check->map_id, verifyOptions());
    std::lock_guard<std::mutex> lock(mutex);
    scheduler->checked(name, std::move(result), at, SchedulerClock::now());
    cv.notify_all();
  }
}

void TileClient::Impl::readFallback(std::vector<TileCheck> checks) {
  for (auto& check : checks) {
    const std::string name = check.response.name;
    TileResponse response = fallback->answer(0, check.map_id, name, 0);
    std::optional<VerifyResult> result;
    if (response.status == ReplyStatus::kOk) {
      result = verifyResponse(std::move(response), check.listed ? &*check.listed : nullptr,
                              check.map_id, verifyOptions());
    }
    std::lock_guard<std::mutex> lock(mutex);
    scheduler->fallbackRead(name, std::move(result), SchedulerClock::now());
    cv.notify_all();
  }
}

}  // namespace duloc::tile_client
