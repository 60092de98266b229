// Private state of TileClient, shared by tile_client.cpp (public API, worker) and
// tile_client_fetch.cpp (selection, fetch state machine, reply handling).
#pragma once

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "duloc/tile_client/dir_tile_transport.hpp"
#include "duloc/tile_client/tile_client.hpp"
#include "duloc/tile_client/tile_lru.hpp"
#include "duloc/tile_client/tile_verify.hpp"

namespace duloc::tile_client {

using Clock = TileClient::Clock;

inline Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

/// One tile being fetched: its attempts and the request ids they used.
struct Fetch {
  std::uint64_t version = 0;  ///< wanted version (0: latest)
  int attempt = 0;
  bool in_flight = false;
  Clock::time_point sent{};
  Clock::time_point next_send{};
  Clock::time_point first_sent{};
  std::vector<std::uint64_t> request_ids;
};

struct TileClient::Impl {
  TileClientConfig config;
  Logger logger;
  std::unique_ptr<TileTransport> transport;
  std::unique_ptr<DirTileTransport> fallback;

  mutable std::mutex mutex;
  mutable std::condition_variable cv;
  std::optional<map_tiles::TileCatalog> catalog;
  bool catalog_from_fallback = false;  ///< no server manifest yet: the directory's is in force
  Eigen::Vector3d p_map = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_map = Eigen::Vector3d::Zero();
  bool have_position = false;
  std::vector<std::string> explicit_wanted;
  std::vector<std::string> wanted;
  std::unordered_set<std::string> wanted_set;
  bool wanted_dirty = true;
  std::map<std::string, Fetch> fetches;
  std::unordered_map<std::uint64_t, std::string> request_tile;
  std::map<std::string, Clock::time_point> resting;  ///< failed tiles and when to try again
  std::vector<std::string> fallback_queue;
  std::deque<std::pair<TileResponse, Clock::time_point>> inbox;  ///< replies not yet checked
  TileLru held;
  std::unordered_set<std::string> outdated;
  TileClientStats stats;
  std::vector<double> latencies_ms;        ///< first request -> last chunk arrived
  std::vector<double> ready_latencies_ms;  ///< first request -> verified, decoded, held
  std::uint64_t next_request_id = 1;
  std::uint64_t rng = 0;
  Clock::time_point started = Clock::now();
  bool stopping = false;
  bool kick = false;  ///< something changed: the worker runs before its tick is over
  std::thread worker;

  VerifyOptions verifyOptions() const { return {config.decode, config.keep_file_bytes}; }
  std::string mapIdLocked() const { return catalog ? catalog->map_id : config.map_id; }
  bool needsLoadLocked(const std::string& name) const {
    return !held.peek(name) || outdated.count(name) > 0;
  }

  void onCatalog(map_tiles::TileCatalog fresh);
  void onResponse(TileResponse response);
  void handleResponse(TileResponse response, Clock::time_point arrived);
  void tick();
  void recomputeWantedLocked();
  void scheduleLocked(Clock::time_point now);
  void sendLocked(Clock::time_point now);
  void retryLaterLocked(const std::string& name, Fetch& fetch, Clock::time_point now, bool at_once);
  void failLocked(const std::string& name, Clock::time_point now);
  void insertLocked(std::shared_ptr<const HeldTile> tile, Clock::time_point first_sent,
                    Clock::time_point arrived);
  void runFallback(std::vector<std::string> names);
  bool allLoadedLocked() const;
};

}  // namespace duloc::tile_client
