// The static prior map as the filter uses it: the precomputed voxel planes of the loaded tiles
// (no k-NN fit per point), looked up by the voxel of a point and the voxels around it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "duloc/core/local_map_hash.hpp"
#include "duloc/core/point_to_plane.hpp"
#include "duloc/core/voxel_key.hpp"

namespace duloc::core {

/// One precomputed plane of the prior map (from a tile), in `map`.
struct PriorPlane {
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  ///< [m]
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();   ///< unit
  float thickness = 0.0f;  ///< rms distance of the voxel's points to the plane [m]
  float planarity = 0.0f;  ///< (l2 - l3) / l1 of the voxel's covariance eigenvalues, 0..1
  std::uint32_t point_count = 0;
};

struct PriorMapParams {
  double voxel_size = 1.0;       ///< [m] edge of the voxels the planes were fitted in (tile header)
  float min_planarity = 0.3f;    ///< weaker planes are not used
  std::uint32_t min_points = 5;  ///< planes fitted to fewer points are not used
  float max_thickness = 0.15f;   ///< [m] thicker (rougher) planes are not used
  double max_centroid_distance =
      1.0;  ///< [m] a point farther from the plane's centroid does not match it
};

/// A plane found for a point: which tile it belongs to, and its thickness (for the noise).
struct PriorMatch {
  MapPlane plane;
  float thickness = 0.0f;
  std::int32_t tile_tag = -1;
};

class PriorMap {
 public:
  explicit PriorMap(const PriorMapParams& params = {});

  /// Adds (or replaces) the planes of one tile; `tile_tag` is the caller's id of the tile.
  void setTile(std::int32_t tile_tag, const std::vector<PriorPlane>& planes);
  void removeTile(std::int32_t tile_tag);
  bool hasTile(std::int32_t tile_tag) const { return tiles_.count(tile_tag) > 0; }
  std::size_t planeCount() const { return index_.size(); }
  /// [bytes] held by the planes and their index.
  std::size_t memoryBytes() const {
    return index_.memoryBytes() + entries_.capacity() * sizeof(Entry);
  }

  /// The best plane near p_map: among the point's voxel and the seven voxels towards its nearest
  /// corner, the usable plane with the smallest |distance| to the point.
  std::optional<PriorMatch> findPlane(const Eigen::Vector3d& p_map) const;
  /// Starts loading the plane of p_map's voxel (a hint, no effect on results), as
  /// LocalMap::prefetch does for a stream of queries.
  void prefetch(const Eigen::Vector3d& p_map) const;

  /// The voxel holding p_map: the one the tiler files the same map point in (voxel_key.hpp).
  /// A query is rounded to float first, as the map's points are stored.
  VoxelKey voxelOf(const Eigen::Vector3d& p_map) const;
  /// The plane held for `voxel` (only usable planes are held).
  std::optional<PriorPlane> planeAt(const VoxelKey& voxel) const;

 private:
  struct Entry {
    PriorPlane plane;
    std::int32_t tile_tag = -1;
  };

  bool usable(const PriorPlane& plane) const;
  std::int32_t allocate(const Entry& entry);

  PriorMapParams params_;
  /// Voxel -> index into entries_, in the local map's blocked open-addressing table (the eight
  /// voxels of a look-up mostly share one block: one probe, no node per plane).
  VoxelIndex index_;
  std::vector<Entry, HugePageAllocator<Entry>> entries_;
  std::vector<std::int32_t> free_entries_;  ///< slots of entries_ freed by removed tiles
  std::unordered_map<std::int32_t, std::vector<VoxelKey>> tiles_;
};

}  // namespace duloc::core
