// Private state of TileClient: the FetchScheduler under one lock, the worker thread that ticks it
// and carries out its work, and the replies queued by the transport's thread (tile_client.cpp,
// tile_client_worker.cpp).
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "duloc/tile_client/dir_tile_transport.hpp"
#include "duloc/tile_client/fetch_scheduler.hpp"
#include "duloc/tile_client/tile_client.hpp"

namespace duloc::tile_client {

struct TileClient::Impl {
  TileClientConfig config;
  Logger logger;
  std::unique_ptr<TileTransport> transport;
  std::unique_ptr<DirTileTransport> fallback;

  mutable std::mutex mutex;
  mutable std::condition_variable cv;
  std::optional<FetchScheduler> scheduler;                   ///< under `mutex`
  std::deque<std::pair<TileResponse, SchedulerTime>> inbox;  ///< replies not yet handled
  bool stopping = false;
  bool kick = false;  ///< something changed: the worker runs before its tick is over
  std::thread worker;

  VerifyOptions verifyOptions() const { return {config.decode, config.keep_file_bytes}; }

  /// On the transport's thread: only queue or hand over, never hash or decode there.
  void onCatalog(map_tiles::TileCatalog fresh);
  void onResponse(TileResponse response);
  /// The worker's loop and one pass of it: replies, then the scheduler's work.
  void run();
  void tick();
  void handleReplies();
  void readFallback(std::vector<TileCheck> checks);
};

}  // namespace duloc::tile_client
