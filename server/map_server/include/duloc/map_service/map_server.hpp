// The map-server role (duloc-mapserver): publishes the tile manifest (durable, so late joiners
// get it), answers tile requests from many clients at once, and republishes the manifest when
// the tile store changes under it (hot reload). One object per process; run() blocks until
// stop(), which any thread (a signal watcher) may call.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "duloc/common/logger.hpp"
#include "duloc/map_tiles/tile_source.hpp"
#include "duloc/wire/map_participant.hpp"

namespace duloc::map_service {

struct MapServerConfig {
  wire::MapParticipantConfig participant;    ///< domain, participant name, profiles file
  std::string server_id;                     ///< empty: "<participant name>-<pid>-<start ms>"
  double poll_interval_s = 1.0;              ///< [s] how often the store is checked for changes
  std::uint64_t cache_bytes = 256ull << 20;  ///< [bytes] verified tile files kept in memory
  /// Read and verify tiles into the cache at start and after each reload (up to cache_bytes, in
  /// manifest order): a cold read and hash check cost several ms per 1 MB tile in the request
  /// path otherwise, and corrupt tiles are reported at once.
  bool preload = true;
  /// [s] how long a request may wait for its client's reply reader to match the reply writer
  /// (discovery is not symmetric in time); older ones are dropped and the client retries.
  double match_wait_s = 10.0;
  std::size_t max_queued_requests = 4096;  ///< beyond this requests are dropped (counted)
  /// [bytes] tile bytes per reply sample. Kept below Fast DDS's ~64 KB fragment size: 2.9 does
  /// not reserve room for the content-filter inline QoS when fragmenting, so fragmented replies
  /// to several filtered readers overflow the message buffer and are never delivered.
  std::uint32_t reply_chunk_bytes = 60000;
  double stats_interval_s = 10.0;  ///< [s] period of the statistics log line; 0: never
};

/// Throws std::invalid_argument naming the field at fault.
void validate(const MapServerConfig& config);

struct MapServerStats {
  std::uint64_t requests = 0;    ///< well-formed requests received
  std::uint64_t malformed = 0;   ///< dropped as malformed
  std::uint64_t queue_full = 0;  ///< dropped because the queue was full
  std::uint64_t duplicates = 0;  ///< dropped: the same client already queued that tile
  std::uint64_t unmatched = 0;   ///< dropped: the client's reader never matched in time
  std::uint64_t replies_ok = 0;
  std::uint64_t not_found = 0;
  std::uint64_t bad_request = 0;
  std::uint64_t unavailable = 0;  ///< listed tile unreadable or corrupt on disk
  std::uint64_t write_failures =
      0;                          ///< write() returned false (history full past max_blocking_time)
  std::uint64_t chunks_sent = 0;  ///< reply samples written
  std::uint64_t bytes_sent = 0;   ///< [bytes] tile payload of OK replies
  double max_write_ms = 0.0;      ///< [ms] longest single write() call
  std::uint64_t manifests_published = 0;
  std::uint64_t manifest_version = 0;  ///< of the last manifest published
  std::uint64_t cache_hits = 0;
  std::uint64_t cache_misses = 0;
};

class MapServer {
 public:
  /// Creates the participant, endpoints and publishes the first manifest; throws naming the
  /// DDS entity or configuration field at fault.
  MapServer(const MapServerConfig& config, std::unique_ptr<map_tiles::TileSource> source,
            const Logger& logger = {});
  ~MapServer();
  MapServer(const MapServer&) = delete;
  MapServer& operator=(const MapServer&) = delete;

  /// Serves until stop(); returns after the worker thread has ended.
  void run();
  /// Thread-safe; run() returns soon after.
  void stop();

  MapServerStats stats() const;
  const std::string& serverId() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duloc::map_service
