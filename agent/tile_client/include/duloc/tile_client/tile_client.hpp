// The agent-side tile client: keeps the prior-map tiles around the vehicle loaded and current.
// It selects tiles within a radius (plus a look-ahead along the velocity), fetches them through
// a TileTransport with per-attempt timeouts and exponential backoff, verifies each against the
// manifest's SHA-256, keeps them in an LRU within a byte budget, falls back to a local tile
// directory when configured, and notices from a new manifest which held tiles are outdated.
// Every public method is thread-safe; a worker thread runs the FetchScheduler (which decides
// what to fetch when) and does the sending, checking and directory reads it asks for.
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
#include "duloc/tile_client/tile_client_config.hpp"
#include "duloc/tile_client/tile_transport.hpp"

namespace duloc::tile_client {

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
