// Geometric change test between two versions of a tile: a merge over their sorted planes, then
// the largest 26-connected cluster of the voxels that differ.
#include "duloc/map_tiles/tile_change.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "duloc/map_tiles/tile_error.hpp"

namespace duloc::map_tiles {
namespace {

bool firm(const VoxelPlane& p, const ChangeParams& params) {
  return p.planarity >= params.min_planarity && p.point_count >= params.min_points;
}

bool samePlane(const VoxelPlane& a, const VoxelPlane& b, const ChangeParams& params) {
  double dot = 0.0, offset = 0.0;
  for (int i = 0; i < 3; ++i) {
    dot += double{a.normal[i]} * b.normal[i];
    offset += double{a.normal[i]} * (double{b.centroid[i]} - a.centroid[i]);
  }
  // Normals carry no sign: compare the unsigned angle.
  return std::abs(offset) <= params.max_offset_m &&
         std::acos(std::min(1.0, std::abs(dot))) <= params.max_angle_rad;
}

// `keys` sorted and unique; flood fill over the 26 neighbours with a binary search per step.
std::size_t largestCluster(const std::vector<VoxelKey>& keys) {
  std::vector<bool> seen(keys.size(), false);
  std::vector<std::size_t> stack;
  std::size_t best = 0;
  for (std::size_t start = 0; start < keys.size(); ++start) {
    if (seen[start]) continue;
    seen[start] = true;
    stack.assign(1, start);
    std::size_t size = 0;
    while (!stack.empty()) {
      const VoxelKey k = keys[stack.back()];
      stack.pop_back();
      ++size;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            const VoxelKey n{k.x + dx, k.y + dy, k.z + dz};
            const auto it = std::lower_bound(keys.begin(), keys.end(), n);
            if (it == keys.end() || !(*it == n)) continue;
            const auto index = static_cast<std::size_t>(it - keys.begin());
            if (!seen[index]) {
              seen[index] = true;
              stack.push_back(index);
            }
          }
        }
      }
    }
    best = std::max(best, size);
  }
  return best;
}

}  // namespace

void validate(const ChangeParams& params) {
  const bool ok = params.max_offset_m >= 0.0 && params.max_angle_rad >= 0.0 &&
                  params.min_planarity >= 0.0 && params.min_planarity <= 1.0 &&
                  params.min_cluster_voxels >= 1;
  if (!ok) {
    throw TileError(TileErrorKind::kInvalidArgument,
                    fmt::format("change detection: max_offset_m {}, max_angle_rad {}, "
                                "min_planarity {} or min_cluster_voxels {} out of range",
                                params.max_offset_m, params.max_angle_rad, params.min_planarity,
                                params.min_cluster_voxels));
  }
}

TileChange compareTiles(const Tile& old_tile, const Tile& new_tile, const ChangeParams& params) {
  const std::vector<VoxelPlane>& a = old_tile.planes;
  const std::vector<VoxelPlane>& b = new_tile.planes;
  TileChange change;
  std::vector<VoxelKey> differing;  // produced in key order by the merge
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i].key < b[j].key)) {
      if (firm(a[i], params)) {
        ++change.firm_old;
        ++change.disappeared;
        differing.push_back(a[i].key);
      }
      ++i;
    } else if (i == a.size() || b[j].key < a[i].key) {
      if (firm(b[j], params)) {
        ++change.appeared;
        differing.push_back(b[j].key);
      }
      ++j;
    } else {
      const bool both_firm = firm(a[i], params) && firm(b[j], params);
      change.firm_old += firm(a[i], params) ? 1 : 0;
      if (both_firm && !samePlane(a[i], b[j], params)) {
        ++change.moved;
        differing.push_back(a[i].key);
      }
      ++i;
      ++j;
    }
  }
  change.largest_cluster = largestCluster(differing);
  change.changed = change.largest_cluster >= params.min_cluster_voxels;
  return change;
}

}  // namespace duloc::map_tiles
