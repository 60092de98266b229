// What a tile client is configured with and what it counts (see tile_client.hpp and
// fetch_scheduler.hpp).
#pragma once

#include <cstdint>
#include <string>

#include "duloc/tile_client/retry_policy.hpp"
#include "duloc/tile_client/tile_selection.hpp"

namespace duloc::tile_client {

struct TileClientConfig {
  std::string client_id = "IGV01";  ///< goes into requests and logs
  std::string map_id;               ///< manifests of other maps are ignored; empty: the first seen
  SelectionParams selection;        ///< 150 m radius, 8 s look-ahead
  RetryParams retry;  ///< 4 s per attempt (doubling to 16 s), 6 attempts, backoff 0.1 .. 5 s
  std::uint64_t memory_budget_bytes = 512ull << 20;  ///< [bytes] held tiles (decoded + kept files)
  std::size_t max_in_flight = 2;  ///< requests outstanding at once (keeps the server queue short)
  bool decode = true;             ///< decode tiles on arrival; undecodable ones are refetched
  bool keep_file_bytes = false;   ///< keep the tile files too (tools and tests)
  std::string fallback_dir;       ///< local tile store for tiles the server cannot deliver
  /// [s] without any manifest by then, the fallback directory's manifest is used (if configured).
  double manifest_timeout_s = 5.0;
  double tick_s =
      0.05;  ///< [s] worker period (timeouts are checked at this rate; arrivals wake it at once)
};

/// Throws std::invalid_argument naming the field at fault.
void validate(const TileClientConfig& config);

struct TileClientStats {
  std::uint64_t manifests = 0;         ///< manifests accepted
  std::uint64_t manifest_version = 0;  ///< of the manifest in force
  std::string server_id;               ///< of the manifest in force
  std::uint64_t requests_sent = 0;
  std::uint64_t tiles_loaded = 0;  ///< verified tiles taken into the cache
  std::uint64_t timeouts = 0;      ///< attempts without reply in time
  std::uint64_t retries = 0;
  std::uint64_t hash_mismatches = 0;  ///< rejected: bytes do not hash to the manifest's SHA-256
  std::uint64_t decode_failures = 0;  ///< rejected: file does not decode as the expected tile
  std::uint64_t not_found = 0;
  std::uint64_t bad_request = 0;
  std::uint64_t unavailable = 0;
  std::uint64_t stale_replies = 0;       ///< replies to no request in flight (duplicates, late)
  std::uint64_t incomplete_replies = 0;  ///< dropped half received (TileTransport)
  std::uint64_t failed_fetches = 0;      ///< fetches that ran out of attempts
  std::uint64_t fallback_loads = 0;      ///< tiles read from the fallback directory
  std::uint64_t evictions = 0;
  std::uint64_t outdated_seen = 0;  ///< held tiles a new manifest made outdated
  std::size_t held_tiles = 0;
  std::uint64_t held_bytes = 0;  ///< [bytes]
  std::size_t wanted_tiles = 0;
};

}  // namespace duloc::tile_client
