// The agent-side tile client: keeps the prior-map tiles around the vehicle loaded and current.
// It selects tiles within a radius (plus a look-ahead along the velocity), fetches them through
// a TileTransport with per-attempt timeouts and exponential backoff, verifies each against the
// manifest's SHA-256, keeps them in an LRU within a byte budget, falls back to a local tile
// directory when configured, and notices from a new manifest which held tiles are outdated.
// Every public method is thread-safe; a worker thread does the fetching.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "duloc/common/logger.hpp"
#include "duloc/map_tiles/tile_catalog.hpp"
#include "duloc/tile_client/held_tile.hpp"
#include "duloc/tile_client/retry_policy.hpp"
#include "duloc/tile_client/tile_selection.hpp"
#include "duloc/tile_client/tile_transport.hpp"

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
  std::uint64_t stale_replies = 0;   ///< replies to no request in flight (duplicates, late)
  std::uint64_t failed_fetches = 0;  ///< fetches that ran out of attempts
  std::uint64_t fallback_loads = 0;  ///< tiles read from the fallback directory
  std::uint64_t evictions = 0;
  std::uint64_t outdated_seen = 0;  ///< held tiles a new manifest made outdated
  std::size_t held_tiles = 0;
  std::uint64_t held_bytes = 0;  ///< [bytes]
  std::size_t wanted_tiles = 0;
};

class TileClient {
 public:
  using Clock = std::chrono::steady_clock;

  /// Starts the transport and the worker; throws std::invalid_argument for a bad config and
  /// map_tiles::TileSourceError for a bad fallback directory.
  TileClient(const TileClientConfig& config, std::unique_ptr<TileTransport> transport,
             const Logger& logger = {});
  ~TileClient();
  TileClient(const TileClient&) = delete;
  TileClient& operator=(const TileClient&) = delete;

  /// The vehicle's position and velocity in `map` (z ignored): selects the tiles to hold.
  void update(const Eigen::Vector3d& p_map, const Eigen::Vector3d& v_map);
  /// Tiles wanted regardless of position (tools, tests); replaces the previous list.
  void want(const std::vector<std::string>& names);

  /// The held tile, or nullptr when it is not (yet) held; marks it recently used.
  std::shared_ptr<const HeldTile> tile(const std::string& name);
  /// Which tile versions this client holds, and whether the latest manifest has newer ones.
  std::vector<HeldTileInfo> heldVersions() const;
  std::optional<map_tiles::TileCatalog> catalog() const;
  /// Wanted tiles not held at the manifest's version.
  std::vector<std::string> missingTiles() const;
  TileClientStats stats() const;
  /// [ms] from the first request of each loaded tile to the arrival of its last byte, in arrival
  /// order (the transport's part).
  std::vector<double> fetchLatenciesMs() const;
  /// [ms] from the first request to the tile being held (hash checked and decoded).
  std::vector<double> readyLatenciesMs() const;

  /// Waits until a manifest is in force; false on timeout.
  bool waitForManifest(std::chrono::milliseconds timeout) const;
  /// Waits until every wanted tile is held at the manifest's version; false on timeout.
  bool waitUntilLoaded(std::chrono::milliseconds timeout) const;
  /// Waits until the manifest in force has at least this version; false on timeout.
  bool waitForManifestVersion(std::uint64_t version, std::chrono::milliseconds timeout) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duloc::tile_client
