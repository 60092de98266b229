// What one tile holds: its header (identity, version, counts, hashes), its points in the `map`
// frame and the local planes precomputed per voxel, so an agent can match point-to-plane
// against the prior map without a k-nearest-neighbour plane fit per point.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "duloc/common/time.hpp"
#include "duloc/core/voxel_key.hpp"
#include "duloc/map_tiles/sha256.hpp"
#include "duloc/map_tiles/tile_id.hpp"

namespace duloc::map_tiles {

/// Tile files this build writes; the decoder reads exactly this version.
constexpr std::uint16_t kTileFormatVersion = 1;

/// One map point in the `map` frame.
struct TilePoint {
  float x = 0.0f;          ///< [m]
  float y = 0.0f;          ///< [m]
  float z = 0.0f;          ///< [m]
  float intensity = 0.0f;  ///< as in the source map (0 when it has none)

  friend bool operator==(const TilePoint& a, const TilePoint& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z && a.intensity == b.intensity;
  }
};

/// Integer key of a cubic voxel in the `map` frame: the core's, so that the prior map finds a
/// plane in the voxel the tiler fitted it in.
using VoxelKey = core::VoxelKey;

/// The least-squares plane through the points of one voxel.
struct VoxelPlane {
  VoxelKey key;
  float centroid[3] = {0.0f, 0.0f, 0.0f};  ///< [m] mean of the voxel's points, `map` frame
  float normal[3] = {0.0f, 0.0f, 1.0f};    ///< unit; oriented z >= 0 (then x >= 0) for determinism
  /// [m] rms distance of the voxel's points to the plane (sqrt of the smallest covariance
  /// eigenvalue): the plane's thickness, a direct noise scale for point-to-plane residuals.
  float thickness_m = 0.0f;
  /// (l2 - l3) / l1 of the covariance eigenvalues l1 >= l2 >= l3: 1 for a perfect plane,
  /// near 0 for a line or an isotropic blob. Agents should skip planes below ~0.3.
  float planarity = 0.0f;
  std::uint32_t point_count = 0;  ///< points the plane was fitted to

  friend bool operator==(const VoxelPlane& a, const VoxelPlane& b);
};

/// Identity and bookkeeping of one tile, as stored in the file header.
struct TileHeader {
  std::uint16_t format_version = kTileFormatVersion;
  std::string map_id;  ///< 1-63 chars of [A-Za-z0-9_.-]
  TileId id;
  double tile_size_m = 50.0;       ///< [m] grid cell edge
  double voxel_size_m = 1.0;       ///< [m] edge of the voxels the planes were fitted in
  std::uint64_t tile_version = 1;  ///< starts at 1, bumped whenever the content changes
  StampNs created_ns = 0;          ///< [ns since epoch] when this version was written
  std::uint64_t point_count = 0;
  std::uint64_t plane_count = 0;
  float min_z_m = 0.0f;             ///< [m] lowest point (0 for an empty tile)
  float max_z_m = 0.0f;             ///< [m] highest point
  std::uint64_t raw_bytes = 0;      ///< uncompressed payload size
  std::uint64_t payload_bytes = 0;  ///< zstd-compressed payload size as stored after the header
  Sha256Digest content_sha256{};    ///< of the uncompressed payload: what the tile *is*
  Sha256Digest payload_sha256{};    ///< of the stored (compressed) payload: catches corruption
};

struct Tile {
  TileHeader header;
  std::vector<TilePoint> points;   ///< canonical order: by voxel key, then x, y, z, intensity
  std::vector<VoxelPlane> planes;  ///< sorted by voxel key, one per voxel with enough points
};

}  // namespace duloc::map_tiles
