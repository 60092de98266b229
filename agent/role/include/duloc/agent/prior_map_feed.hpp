// Keeps the estimator's prior map equal to the tiles the tile client holds: a tile that arrives
// (or arrives in a new version) replaces its planes, a tile the client let go is removed. Runs on
// the estimator's thread between sweeps, so the estimator never sees a half-updated map. The same
// tiles' points feed the prior-map occupancy of the map-change evidence.
#pragma once

#include <map>
#include <string>

#include "duloc/agent/health_accumulator.hpp"
#include "duloc/common/logger.hpp"
#include "duloc/core/map_occupancy.hpp"
#include "duloc/core/prior_map.hpp"
#include "duloc/tile_client/tile_client.hpp"

namespace duloc::agent {

class PriorMapFeed {
 public:
  /// Both must outlive this object. The occupancy grid takes the tile size of the client's catalog
  /// at construction (50 m without one).
  PriorMapFeed(tile_client::TileClient& client, core::PriorMap& prior, const Logger& logger = {});

  /// Applies what changed since the last call; returns the number of tiles set or removed.
  int sync();
  /// The tile versions in the prior map, with the manifest they come from.
  TileUsage usage() const;
  std::size_t tiles() const { return loaded_.size(); }
  /// Where the loaded tiles hold points (for core::Estimator::setMapOccupancy); lives as long as
  /// this object.
  const core::MapOccupancy* occupancy() const { return &occupancy_; }

 private:
  tile_client::TileClient& client_;
  core::PriorMap& prior_;
  core::MapOccupancy occupancy_;
  Logger logger_;
  std::map<std::string, std::uint64_t> loaded_;  ///< tile name -> version in the prior map
};

}  // namespace duloc::agent
