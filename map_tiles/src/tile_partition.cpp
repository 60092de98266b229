// In-place partition of a map's points by tile, so a tiler run holds one copy of the map plus
// 4 bytes per point (a port map of tens of millions of points would otherwise need two copies).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "duloc/map_tiles/tile_error.hpp"
#include "duloc/map_tiles/tiler.hpp"

namespace duloc::map_tiles {
namespace {

bool finite(const TilePoint& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
         std::isfinite(p.intensity);
}

}  // namespace

std::vector<TileRange> partitionByTile(std::vector<TilePoint>& points, double tile_size_m,
                                       std::size_t* dropped) {
  const auto kept_end = std::stable_partition(points.begin(), points.end(), finite);
  if (dropped != nullptr) *dropped = static_cast<std::size_t>(points.end() - kept_end);
  points.erase(kept_end, points.end());

  // Dense bucket per tile, numbered in id order so the ranges come out sorted.
  std::unordered_map<TileId, std::uint32_t, TileIdHash> bucket_of;
  for (const TilePoint& p : points) bucket_of.emplace(tileIdAt(p.x, p.y, tile_size_m), 0);
  std::vector<TileId> ids;
  ids.reserve(bucket_of.size());
  for (const auto& entry : bucket_of) ids.push_back(entry.first);
  std::sort(ids.begin(), ids.end());
  for (std::uint32_t b = 0; b < ids.size(); ++b) bucket_of[ids[b]] = b;
  std::vector<std::uint32_t> bucket(points.size());
  std::vector<std::size_t> count(ids.size() + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    bucket[i] = bucket_of[tileIdAt(points[i].x, points[i].y, tile_size_m)];
    ++count[bucket[i] + 1];
  }
  std::vector<TileRange> ranges(ids.size());
  for (std::size_t b = 0; b < ids.size(); ++b) {
    count[b + 1] += count[b];
    ranges[b] = TileRange{ids[b], count[b], count[b + 1]};
  }
  // American-flag permutation: swap each point straight into the next free slot of its bucket.
  std::vector<std::size_t> next(count.begin(), count.end() - 1);
  for (std::size_t b = 0; b < ids.size(); ++b) {
    while (next[b] < ranges[b].end) {
      const std::size_t i = next[b];
      const std::uint32_t home = bucket[i];
      if (home == b) {
        ++next[b];
        continue;
      }
      const std::size_t j = next[home]++;
      std::swap(points[i], points[j]);
      std::swap(bucket[i], bucket[j]);
    }
  }
  return ranges;
}

}  // namespace duloc::map_tiles
