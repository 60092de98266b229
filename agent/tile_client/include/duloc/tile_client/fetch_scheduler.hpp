// The tile client's decisions, single-threaded and with the clock passed in: which tiles are
// wanted, when a request goes out, times out, is retried or given up (then the fallback directory
// or a rest), how a manifest (a new server after a restart, a re-tiled map) changes what is held,
// and which replies are taken. It does no I/O and has no threads or locks: TileClient calls it
// under its own lock and carries out the work it returns (send requests, read the fallback
// directory, hash and decode replies), so every schedule can be tested step by step in time.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "duloc/common/logger.hpp"
#include "duloc/map_tiles/tile_catalog.hpp"
#include "duloc/tile_client/held_tile.hpp"
#include "duloc/tile_client/tile_client_config.hpp"
#include "duloc/tile_client/tile_lru.hpp"
#include "duloc/tile_client/tile_transport.hpp"
#include "duloc/tile_client/tile_verify.hpp"

namespace duloc::tile_client {

using SchedulerClock = std::chrono::steady_clock;
using SchedulerTime = SchedulerClock::time_point;

/// [s] as a duration of the scheduler's clock.
inline SchedulerClock::duration secondsOf(double s) {
  return std::chrono::duration_cast<SchedulerClock::duration>(std::chrono::duration<double>(s));
}

/// A request to send now.
struct TileRequest {
  std::uint64_t request_id = 0;
  std::string map_id;
  std::string name;
  std::uint64_t version = 0;  ///< 0: the latest
};

/// A tile to check (hash, decode) against what the manifest lists before it may be held: a
/// server's reply, or a tile to read from the fallback directory (`response` then empty).
struct TileCheck {
  TileResponse response;
  std::optional<map_tiles::TileCatalogEntry> listed;  ///< the manifest's entry, if it lists it
  std::string map_id;
};

/// What the scheduler wants done now, in this order.
struct FetchWork {
  bool read_fallback_catalog = false;  ///< no manifest in time: call useFallbackCatalog()
  std::vector<TileRequest> requests;   ///< send each, then report with sent()
  /// read from the directory, then fallbackRead(); till then not asked of the server again
  std::vector<TileCheck> fallback;
};

class FetchScheduler {
 public:
  /// `has_fallback`: a fallback directory is configured. `random_seed` drives the jitter.
  FetchScheduler(const TileClientConfig& config, bool has_fallback, std::uint64_t random_seed,
                 SchedulerTime started, std::string transport_name, const Logger& logger = {});

  /// The vehicle's position and velocity in `map` (z ignored).
  void setPosition(const Eigen::Vector3d& p_map, const Eigen::Vector3d& v_map);
  /// Tiles wanted regardless of position; replaces the previous list.
  void want(const std::vector<std::string>& names);

  /// A manifest from a server; one of another map is ignored (false).
  bool onCatalog(map_tiles::TileCatalog fresh, SchedulerTime now);
  /// The fallback directory's manifest, after read_fallback_catalog.
  void useFallbackCatalog(map_tiles::TileCatalog local);

  /// A reply as it arrived: an error status is handled here (nullopt); an OK reply to a fetch
  /// in progress comes back to be checked, then goes to checked(). Replies to nothing in flight
  /// (late, duplicated, for a tile no longer wanted) are counted and dropped.
  std::optional<TileCheck> onReply(TileResponse response, SchedulerTime now);
  /// The check of an OK reply: held, or fetched again when it failed.
  void checked(const std::string& name, VerifyResult result, SchedulerTime arrived,
               SchedulerTime now);
  /// The fallback directory's tile (nullopt: the directory has no readable tile of that name).
  void fallbackRead(const std::string& name, std::optional<VerifyResult> result, SchedulerTime now);

  /// Timeouts, retries and new requests due at `now`; `transport_ready`: a server is matched.
  FetchWork tick(SchedulerTime now, bool transport_ready);
  /// Whether the transport took a request tick() returned.
  void sent(bool accepted);

  /// The held tile (nullptr when not held); marks it recently used.
  std::shared_ptr<const HeldTile> tile(const std::string& name);
  std::vector<HeldTileInfo> heldVersions() const;
  const std::optional<map_tiles::TileCatalog>& catalog() const { return catalog_; }
  std::vector<std::string> missingTiles() const;
  /// Every wanted tile is held at the manifest's version.
  bool allLoaded() const;
  TileClientStats stats() const;
  const std::vector<double>& fetchLatenciesMs() const { return latencies_ms_; }
  const std::vector<double>& readyLatenciesMs() const { return ready_latencies_ms_; }
  /// Fetches in progress (requested, waiting to be, or backing off).
  std::size_t fetchesInProgress() const { return fetches_.size(); }

 private:
  /// One tile being fetched: its attempts and the request ids they used.
  struct Fetch {
    std::uint64_t version = 0;  ///< wanted version (0: latest)
    int attempt = 0;
    bool in_flight = false;
    SchedulerTime sent{};
    SchedulerTime next_send{};
    SchedulerTime first_sent{};
    std::vector<std::uint64_t> request_ids;
  };
  using FetchMap = std::map<std::string, Fetch>;

  std::string mapId() const { return catalog_ ? catalog_->map_id : config_.map_id; }
  bool needsLoad(const std::string& name) const;
  std::optional<map_tiles::TileCatalogEntry> listed(const std::string& name) const;
  void markOutdated();
  void recomputeWanted();
  void dropUnwanted();
  void startWanted(SchedulerTime now);
  void expireAttempts(SchedulerTime now);
  void sendDue(SchedulerTime now, bool transport_ready, FetchWork& work);
  /// Ends a fetch (its request ids no longer match replies); returns the next entry.
  FetchMap::iterator endFetch(FetchMap::iterator it);
  /// The attempt is over: back off (or retry at once), or fail when attempts are used up.
  void retryLater(FetchMap::iterator it, SchedulerTime now, bool at_once);
  void fail(FetchMap::iterator it, SchedulerTime now);
  void hold(std::shared_ptr<const HeldTile> tile, SchedulerTime first_sent, SchedulerTime arrived,
            SchedulerTime now);

  TileClientConfig config_;
  bool has_fallback_;
  std::uint64_t rng_;
  SchedulerTime started_;
  std::string transport_name_;
  Logger logger_;

  std::optional<map_tiles::TileCatalog> catalog_;
  bool catalog_from_fallback_ = false;  ///< no server manifest yet: the directory's is in force
  Eigen::Vector3d p_map_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_map_ = Eigen::Vector3d::Zero();
  bool have_position_ = false;
  std::vector<std::string> explicit_wanted_;
  std::vector<std::string> wanted_;
  std::unordered_set<std::string> wanted_set_;
  bool wanted_dirty_ = true;
  FetchMap fetches_;
  std::unordered_map<std::uint64_t, std::string> request_tile_;
  std::map<std::string, SchedulerTime> resting_;  ///< failed tiles and when to try again
  std::vector<std::string> fallback_queue_;
  std::unordered_set<std::string> at_fallback_;  ///< handed out to be read from the directory
  TileLru held_;
  std::unordered_set<std::string> outdated_;
  TileClientStats stats_;
  std::vector<double> latencies_ms_;        ///< first request -> last chunk arrived
  std::vector<double> ready_latencies_ms_;  ///< first request -> checked and held
  std::uint64_t next_request_id_ = 1;
};

}  // namespace duloc::tile_client
