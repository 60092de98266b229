// The map-server role (see map_server.hpp): a sender thread answers queued requests one by one
// with synchronous writes, while run() watches the store and republishes the manifest.
#include "duloc/map_service/map_server.hpp"

#include <duloc/wire/gen/map_service.h>
#include <fastdds/rtps/common/WriteParams.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "duloc/map_service/request_check.hpp"
#include "duloc/map_service/tile_bytes_cache.hpp"
#include "duloc/wire/catalog_msgs.hpp"
#include "request_intake.hpp"

namespace duloc::map_service {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

std::int64_t wallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string defaultServerId(const std::string& name) {
  return name + "-" + std::to_string(::getpid()) + "-" + std::to_string(wallNs() / 1'000'000);
}

}  // namespace

void validate(const MapServerConfig& config) {
  validate(config.participant);
  if (!(config.poll_interval_s > 0.0))
    throw std::invalid_argument("map server: poll_interval_s must be > 0");
  if (!(config.match_wait_s > 0.0))
    throw std::invalid_argument("map server: match_wait_s must be > 0");
  if (config.max_queued_requests == 0)
    throw std::invalid_argument("map server: max_queued_requests must be > 0");
  if (config.stats_interval_s < 0.0)
    throw std::invalid_argument("map server: stats_interval_s must be >= 0");
  if (config.reply_chunk_bytes < 1024 || config.reply_chunk_bytes > 63000) {
    throw std::invalid_argument("map server: reply_chunk_bytes must be in 1024..63000");
  }
}

struct MapServer::Impl {
  Impl(const MapServerConfig& cfg, std::unique_ptr<map_tiles::TileSource> src, const Logger& log)
      : config(cfg),
        source(std::move(src)),
        logger(log),
        cache(cfg.cache_bytes),
        intake(cfg.max_queued_requests, log) {
    if (!source) throw std::invalid_argument("map server: no tile source");
    server_id =
        config.server_id.empty() ? defaultServerId(config.participant.name) : config.server_id;
    participant = std::make_unique<wire::MapParticipant>(config.participant, logger);
    manifest_writer = participant->createWriter(wire::Endpoint::kManifestWriter);
    reply_writer = participant->createWriter(wire::Endpoint::kReplyWriter, &intake);
    request_reader = participant->createReader(wire::Endpoint::kRequestReader, &intake);
    catalog = source->catalog();
    catalog.server_id = server_id;
    publishManifest();
  }

  ~Impl() {
    stopping = true;
    intake.wake();
    if (sender.joinable()) sender.join();
    participant.reset();  // entities go before the listener (intake) they point to
  }

  void publishManifest();
  void preloadCache();
  void watchStore();
  void senderLoop();
  void servePark(std::deque<QueuedRequest>& parked);
  bool writeChunks(msg::TileReply& reply, const map_tiles::TileBytes& bytes,
                   const eprosima::fastrtps::rtps::SampleIdentity& identity);
  void serve(const QueuedRequest& queued);
  map_tiles::TileBytes loadBytes(const std::string& name, std::uint64_t version);
  void recordWrite(double ms, bool ok);
  void logStats() const;
  MapServerStats snapshot() const;

  MapServerConfig config;
  std::unique_ptr<map_tiles::TileSource> source;
  Logger logger;
  TileBytesCache cache;
  RequestIntake intake;  // declared before participant: outlives the entities using it
  std::unique_ptr<wire::MapParticipant> participant;
  dds::DataWriter* manifest_writer = nullptr;
  dds::DataWriter* reply_writer = nullptr;
  dds::DataReader* request_reader = nullptr;
  std::string server_id;

  mutable std::mutex catalog_mutex;
  map_tiles::TileCatalog catalog;

  std::thread sender;
  std::atomic<bool> stopping{false};
  std::mutex stop_mutex;
  std::condition_variable stop_cv;

  mutable std::mutex stats_mutex;
  MapServerStats stats;
};

void MapServer::Impl::publishManifest() {
  map_tiles::TileCatalog snapshot_catalog;
  {
    std::lock_guard<std::mutex> lock(catalog_mutex);
    snapshot_catalog = catalog;
  }
  msg::TileManifest manifest = wire::toMsg(snapshot_catalog, wallNs());
  if (!manifest_writer->write(&manifest)) {
    logger.error("cannot publish manifest version {}", snapshot_catalog.manifest_version);
    return;
  }
  std::lock_guard<std::mutex> lock(stats_mutex);
  stats.manifests_published++;
  stats.manifest_version = snapshot_catalog.manifest_version;
  logger.info("manifest of map '{}' version {} published: {} tiles", snapshot_catalog.map_id,
              snapshot_catalog.manifest_version, snapshot_catalog.tiles.size());
}

void MapServer::Impl::preloadCache() {
  const auto t0 = Clock::now();
  std::uint64_t bytes = 0;
  std::size_t tiles = 0;
  std::size_t bad = 0;
  map_tiles::TileCatalog snapshot;
  {
    std::lock_guard<std::mutex> lock(catalog_mutex);
    snapshot = catalog;
  }
  for (const auto& entry : snapshot.tiles) {
    if (bytes + entry.size_bytes > config.cache_bytes) break;
    bytes += entry.size_bytes;
    if (cache.get(entry.name, entry.version)) continue;
    try {
      cache.put(entry.name, entry.version,
                std::make_shared<const std::vector<std::uint8_t>>(
                    source->readTile(entry.name, entry.version)));
      tiles++;
    } catch (const map_tiles::TileSourceError& e) {
      bad++;
      logger.error("{}", e.what());
    }
  }
  logger.info("preloaded {} tiles ({:.1f} MB) in {:.0f} ms{}", tiles,
              static_cast<double>(bytes) / 1048576.0,
              std::chrono::duration<double, std::milli>(Clock::now() - t0).count(),
              bad > 0 ? fmt::format(", {} corrupt", bad) : std::string());
}

void MapServer::Impl::watchStore() {
  try {
    if (!source->refresh()) return;
  } catch (const std::exception& e) {
    logger.error("{}", e.what());
    return;
  }
  {
    std::lock_guard<std::mutex> lock(catalog_mutex);
    catalog = source->catalog();
    catalog.server_id = server_id;
  }
  logger.info("tile store changed: hot reload");
  publishManifest();
  if (config.preload) preloadCache();
}

map_tiles::TileBytes MapServer::Impl::loadBytes(const std::string& name, std::uint64_t version) {
  if (map_tiles::TileBytes cached = cache.get(name, version)) {
    std::lock_guard<std::mutex> lock(stats_mutex);
    stats.cache_hits++;
    return cached;
  }
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(source->readTile(name, version));
  cache.put(name, version, bytes);
  std::lock_guard<std::mutex> lock(stats_mutex);
  stats.cache_misses++;
  return bytes;
}

void MapServer::Impl::recordWrite(double ms, bool ok) {
  std::lock_guard<std::mutex> lock(stats_mutex);
  stats.max_write_ms = std::max(stats.max_write_ms, ms);
  if (!ok) stats.write_failures++;
}

void MapServer::Impl::serve(const QueuedRequest& queued) {
  const msg::TileRequest& request = queued.request;
  msg::TileReply reply;
  reply.request_id(request.request_id());
  reply.client_id(request.client_id());
  reply.tile_id(request.tile_id());
  RequestVerdict verdict;
  {
    std::lock_guard<std::mutex> lock(catalog_mutex);
    reply.map_id(catalog.map_id);
    verdict = checkRequest(request, catalog);
    if (verdict.entry != nullptr) {
      reply.version(verdict.entry->version);
      reply.sha256(verdict.entry->sha256);
    }
  }
  map_tiles::TileBytes bytes;
  if (verdict.status == msg::TILE_OK) {
    try {
      bytes = loadBytes(request.tile_id(), reply.version());
    } catch (const map_tiles::TileSourceError& e) {
      verdict.status = msg::TILE_UNAVAILABLE;
      verdict.message = e.what();
      logger.error("{}", e.what());
    }
  }
  reply.status(verdict.status);
  reply.message(verdict.message);
  const bool ok = writeChunks(reply, bytes, queued.identity);
  std::lock_guard<std::mutex> lock(stats_mutex);
  switch (verdict.status) {
    case msg::TILE_OK:
      if (!ok) break;
      stats.replies_ok++;
      stats.bytes_sent += bytes->size();
      break;
    case msg::TILE_NOT_FOUND:
      stats.not_found++;
      break;
    case msg::TILE_BAD_REQUEST:
      stats.bad_request++;
      break;
    case msg::TILE_UNAVAILABLE:
      stats.unavailable++;
      break;
  }
}

bool MapServer::Impl::writeChunks(msg::TileReply& reply, const map_tiles::TileBytes& bytes,
                                  const eprosima::fastrtps::rtps::SampleIdentity& identity) {
  const std::size_t total = bytes ? bytes->size() : 0;
  const std::size_t chunk = config.reply_chunk_bytes;
  const auto count = static_cast<std::uint32_t>(total == 0 ? 1 : (total + chunk - 1) / chunk);
  reply.chunk_count(count);
  reply.total_bytes(total);
  for (std::uint32_t i = 0; i < count; ++i) {
    // Fresh per sample: write() overwrites the params' identities with the written sample's.
    eprosima::fastrtps::rtps::WriteParams params;
    params.related_sample_identity(identity);
    reply.chunk_index(i);
    const std::size_t begin = std::min(total, std::size_t{i} * chunk);
    const std::size_t end = std::min(total, begin + chunk);
    if (bytes) {
      reply.data().assign(bytes->begin() + static_cast<long>(begin),
                          bytes->begin() + static_cast<long>(end));
    } else {
      reply.data().clear();
    }
    const auto t0 = Clock::now();
    const bool ok = reply_writer->write(&reply, params);
    recordWrite(std::chrono::duration<double, std::milli>(Clock::now() - t0).count(), ok);
    if (!ok) return false;  // the client's attempt times out and it asks again
  }
  std::lock_guard<std::mutex> lock(stats_mutex);
  stats.chunks_sent += count;
  return true;
}

void MapServer::Impl::servePark(std::deque<QueuedRequest>& parked) {
  const auto match_wait = std::chrono::duration<double>(config.match_wait_s);
  for (std::size_t n = parked.size(); n > 0 && !stopping; --n) {
    QueuedRequest queued = std::move(parked.front());
    parked.pop_front();
    if (intake.replyReaderMatched(queued.identity.writer_guid().guidPrefix)) {
      serve(queued);
    } else if (Clock::now() - queued.received > match_wait) {
      std::lock_guard<std::mutex> lock(stats_mutex);
      stats.unmatched++;
    } else {
      parked.push_back(std::move(queued));
    }
  }
}

void MapServer::Impl::senderLoop() {
  // Requests whose client reader the reply writer has not matched yet wait here (FIFO); a match
  // event wakes next(), so they are served as soon as discovery has caught up.
  std::deque<QueuedRequest> parked;
  while (!stopping) {
    std::optional<QueuedRequest> next =
        intake.next(std::chrono::milliseconds(parked.empty() ? 200 : 20));
    if (next) {
      if (intake.replyReaderMatched(next->identity.writer_guid().guidPrefix)) {
        serve(*next);
      } else {
        parked.push_back(std::move(*next));
      }
    }
    if (!parked.empty()) servePark(parked);
  }
}

MapServerStats MapServer::Impl::snapshot() const {
  MapServerStats out;
  {
    std::lock_guard<std::mutex> lock(stats_mutex);
    out = stats;
  }
  out.requests = intake.counters().requests.load();
  out.malformed = intake.counters().malformed.load();
  out.queue_full = intake.counters().queue_full.load();
  out.duplicates = intake.counters().duplicates.load();
  return out;
}

void MapServer::Impl::logStats() const {
  const MapServerStats s = snapshot();
  logger.info(
      "requests {} (malformed {}, queue full {}, duplicate {}, unmatched {}), ok {} "
      "({:.1f} MB), not found {}, bad {}, unavailable {}, write failures {}, max write "
      "{:.1f} ms, cache {:.1f} MB",
      s.requests, s.malformed, s.queue_full, s.duplicates, s.unmatched, s.replies_ok,
      static_cast<double>(s.bytes_sent) / 1048576.0, s.not_found, s.bad_request, s.unavailable,
      s.write_failures, s.max_write_ms, static_cast<double>(cache.bytes()) / 1048576.0);
}

MapServer::MapServer(const MapServerConfig& config, std::unique_ptr<map_tiles::TileSource> source,
                     const Logger& logger) {
  validate(config);
  impl_ = std::make_unique<Impl>(config, std::move(source), logger);
}

MapServer::~MapServer() = default;

void MapServer::run() {
  Impl& s = *impl_;
  if (s.config.preload) s.preloadCache();
  s.logger.info("serving map '{}' on domain {} as {} ({})", s.catalog.map_id,
                s.config.participant.domain_id, s.server_id, s.participant->qosSource());
  s.sender = std::thread([&s] { s.senderLoop(); });
  auto next_stats = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(s.config.stats_interval_s));
  const auto poll = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(s.config.poll_interval_s));
  std::unique_lock<std::mutex> lock(s.stop_mutex);
  while (!s.stopping) {
    s.stop_cv.wait_for(lock, poll, [&s] { return s.stopping.load(); });
    if (s.stopping) break;
    lock.unlock();
    s.watchStore();
    if (s.config.stats_interval_s > 0.0 && Clock::now() >= next_stats) {
      s.logStats();
      next_stats += std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(s.config.stats_interval_s));
    }
    lock.lock();
  }
  lock.unlock();
  s.intake.wake();
  if (s.sender.joinable()) s.sender.join();
  s.logStats();
  s.logger.info("stopped");
}

void MapServer::stop() {
  {
    std::lock_guard<std::mutex> lock(impl_->stop_mutex);
    impl_->stopping = true;
  }
  impl_->stop_cv.notify_all();
  impl_->intake.wake();
}

MapServerStats MapServer::stats() const { return impl_->snapshot(); }

const std::string& MapServer::serverId() const { return impl_->server_id; }

}  // namespace duloc::map_service
