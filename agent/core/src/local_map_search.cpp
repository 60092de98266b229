// The local map's exact k-NN search. The home voxel settles a first bound (the k-th distance so
// far, or the radius); then rings of neighbours at Chebyshev distance 1, 2, ... are visited, each
// restricted per axis to the voxels the bound can still reach, until a ring lies wholly beyond it.
// The search is bound by memory latency: per query, the per-axis distances and block positions
// are tabulated once, each block of the index is looked up once, and a ring's occupied voxels are
// prefetched together before they are scanned.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "duloc/core/local_map.hpp"

namespace duloc::core {
namespace {

constexpr std::int32_t kMaxWidth = 2 * kMaxSearchRings + 1;
constexpr std::int32_t kBlockEdge = 1 << VoxelIndex::kBlockBits;
constexpr std::int32_t kMaxBlockReach = (kMaxSearchRings + kBlockEdge - 1) / kBlockEdge;
constexpr std::int32_t kMaxBlockWidth = 2 * kMaxBlockReach + 1;

/// Per axis and per voxel step d in [-rings, rings]: squared distance from the query to that slab,
/// block step (shifted to be >= 0) and the cell bits inside the block.
/// Left uninitialised on purpose: zeroing them cost more than the rest of a cached query.
struct AxisTable {
  std::array<double, kMaxWidth> gap_sq;
  std::array<std::int32_t, kMaxWidth> block;
  std::array<std::uint32_t, kMaxWidth> cell;
};

AxisTable axisTable(std::int32_t home, double q, double s, std::int32_t rings, std::int32_t reach, int cell_shift) {
  AxisTable t;  // entries outside [-rings, rings] stay unset and unread
  const std::uint32_t u = VoxelIndex::biased(home);
  const auto home_block = static_cast<std::int32_t>(u >> VoxelIndex::kBlockBits);
  for (std::int32_t d = -rings; d <= rings; ++d) {
    const auto i = static_cast<std::size_t>(d + rings);
    const double gap = d > 0 ? d * s - q : (d < 0 ? q - (d + 1) * s : 0.0);
    t.gap_sq[i] = gap * gap;
    const std::uint32_t v = u + static_cast<std::uint32_t>(d);  // u >= rings: no wrap inside the limit
    t.block[i] = static_cast<std::int32_t>(v >> VoxelIndex::kBlockBits) - home_block + reach;
    t.cell[i] = (v & static_cast<std::uint32_t>(kBlockEdge - 1)) << cell_shift;
  }
  return t;
}

}  // namespace

/// A neighbour candidate: squared distance in voxel-local float coordinates and where it lives.
/// No member initialisers: nearest() keeps an array of kMaxNeighbours and fills what it uses.
struct LocalMap::Candidate {
  float distance_sq;
  std::int32_t slot;
  std::uint32_t index;   ///< point in the voxel
  std::int32_t dx;       ///< the voxel is home + (dx, dy, dz)
  std::int32_t dy;
  std::int32_t dz;
};

/// The k best so far, unordered (sorted once at the end): a better candidate replaces the worst,
/// which avoids the unpredictable branches of keeping the set sorted on every insertion.
struct LocalMap::Neighbourhood {
  Candidate* best;
  std::size_t k;
  std::size_t found;
  std::size_t worst;  ///< index of the farthest of best[0, k) once found == k
  float bound;        ///< squared radius, then the farthest's squared distance once full

  bool accepts(float d2) const { return found < k ? d2 <= bound : d2 < bound; }
  void add(const Candidate& c) {
    if (found < k) {
      best[found++] = c;
      if (found < k) return;
    } else {
      best[worst] = c;
    }
    worst = 0;
    for (std::size_t i = 1; i < k; ++i) worst = best[i].distance_sq > best[worst].distance_sq ? i : worst;
    bound = best[worst].distance_sq;
  }
};

void LocalMap::initSearch() {
  rings_ = static_cast<std::int32_t>(std::ceil(params_.max_search_radius * inv_voxel_size_ - 1e-9));
  rings_ = std::clamp(rings_, 1, kMaxSearchRings);
}

void LocalMap::scanVoxel(std::int32_t slot, const std::int32_t (&offset)[3], const Eigen::Vector3f& q_local,
                         Neighbourhood& hood) const {
  const std::uint32_t count = countOf(slot);
  const std::size_t n = params_.max_points_per_voxel;
  const float* xs = pointsOf(slot);
  const float* ys = xs + n;
  const float* zs = ys + n;
  constexpr std::uint32_t kChunk = 32;
  float d2[kChunk];
  for (std::uint32_t base = 0; base < count; base += kChunk) {
    const std::uint32_t m = std::min(kChunk, count - base);
    for (std::uint32_t i = 0; i < m; ++i) {  // vectorised
      const float dx = xs[base + i] - q_local.x();
      const float dy = ys[base + i] - q_local.y();
      const float dz = zs[base + i] - q_local.z();
      d2[i] = dx * dx + dy * dy + dz * dz;
    }
    for (std::uint32_t i = 0; i < m; ++i) {
      if (hood.accepts(d2[i])) hood.add(Candidate{d2[i], slot, base + i, offset[0], offset[1], offset[2]});
    }
  }
}

std::size_t LocalMap::nearest(const Eigen::Vector3d& p_map, std::size_t k, double max_distance,
                              std::vector<Eigen::Vector3d>& neighbours,
                              std::vector<double>* squared_distances) const {
  if (k > kMaxNeighbours) {
    throw std::invalid_argument("LocalMap::nearest: k = " + std::to_string(k) + " exceeds kMaxNeighbours");
  }
  neighbours.clear();
  if (squared_distances != nullptr) squared_distances->clear();
  const double radius = std::min(max_distance, params_.max_search_radius);
  if (k == 0 || !(radius > 0.0) || index_.size() == 0 || !p_map.allFinite() ||
      !(p_map.cwiseAbs().maxCoeff() < (kVoxelCoordLimit - kMaxSearchRings - 1) * params_.voxel_size)) {
    return 0;
  }

  Candidate best[kMaxNeighbours];
  Neighbourhood hood{best, k, 0, 0, static_cast<float>(radius * radius)};

  const VoxelCoord home = coordOf(p_map);
  const Eigen::Vector3d q = p_map - originOf(home);  // in [0, voxel_size)^3
  const double s = params_.voxel_size;
  const std::int32_t reach = (rings_ + kBlockEdge - 1) / kBlockEdge;
  const std::int32_t block_width = 2 * reach + 1;
  const AxisTable ax = axisTable(home.x, q.x(), s, rings_, reach, 2 * VoxelIndex::kBlockBits);
  const AxisTable ay = axisTable(home.y, q.y(), s, rings_, reach, VoxelIndex::kBlockBits);
  const AxisTable az = axisTable(home.z, q.z(), s, rings_, reach, 0);
  const std::uint32_t home_bx = VoxelIndex::biased(home.x) >> VoxelIndex::kBlockBits;
  const std::uint32_t home_by = VoxelIndex::biased(home.y) >> VoxelIndex::kBlockBits;
  const std::uint32_t home_bz = VoxelIndex::biased(home.z) >> VoxelIndex::kBlockBits;

  // The blocks around the home voxel, each looked up once, when first needed.
  std::array<const VoxelIndex::Block*, kMaxBlockWidth * kMaxBlockWidth * kMaxBlockWidth> blocks;
  std::array<bool, kMaxBlockWidth * kMaxBlockWidth * kMaxBlockWidth> looked_up;
  std::fill_n(looked_up.begin(), block_width * block_width * block_width, false);
  std::fill_n(blocks.begin(), block_width * block_width * block_width, nullptr);
  const auto slotAt = [&](std::size_t ix, std::size_t iy, std::size_t iz) {
    const std::int32_t bx = ax.block[ix];
    const std::int32_t by = ay.block[iy];
    const std::int32_t bz = az.block[iz];
    const auto b = static_cast<std::size_t>((bx * block_width + by) * block_width + bz);
    if (!looked_up[b]) {
      looked_up[b] = true;
      blocks[b] = index_.block(VoxelIndex::packBlockKey(home_bx + static_cast<std::uint32_t>(bx - reach),
                                                        home_by + static_cast<std::uint32_t>(by - reach),
                                                        home_bz + static_cast<std::uint32_t>(bz - reach)));
    }
    return blocks[b] == nullptr ? VoxelIndex::kNotFound : blocks[b]->slots[ax.cell[ix] | ay.cell[iy] | az.cell[iz]];
  };

  const auto r = static_cast<std::size_t>(rings_);
  const auto boxSq = [&](std::int32_t dx, std::int32_t dy, std::int32_t dz) {
    return ax.gap_sq[static_cast<std::size_t>(dx) + r] + ay.gap_sq[static_cast<std::size_t>(dy) + r] +
           az.gap_sq[static_cast<std::size_t>(dz) + r];
  };
  const auto bound = [&] { return static_cast<double>(hood.bound); };
  const auto scan = [&](std::int32_t slot, std::int32_t dx, std::int32_t dy, std::int32_t dz) {
    const Eigen::Vector3f q_local(static_cast<float>(q.x() - dx * s), static_cast<float>(q.y() - dy * s),
                                  static_cast<float>(q.z() - dz * s));
    const std::int32_t offset[3] = {dx, dy, dz};
    scanVoxel(slot, offset, q_local, hood);
  };
  const std::int32_t home_slot = slotAt(r, r, r);
  if (home_slot >= 0) scan(home_slot, 0, 0, 0);

  constexpr std::size_t kBatch = 32;
  struct Pending {
    std::int32_t slot, dx, dy, dz;
  };
  Pending batch[kBatch];
  std::size_t pending = 0;
  const auto flush = [&] {
    for (std::size_t j = 0; j < pending; ++j) {
      const Pending& p = batch[j];
      if (boxSq(p.dx, p.dy, p.dz) <= bound()) scan(p.slot, p.dx, p.dy, p.dz);
    }
    pending = 0;
  };
  const std::size_t block_bytes = stride_ * sizeof(float);
  for (std::int32_t ring = 1; ring <= rings_; ++ring) {
    // Per axis, the steps within the ring whose slab the bound still reaches.
    std::int32_t lo[3];
    std::int32_t hi[3];
    const AxisTable* axes[3] = {&ax, &ay, &az};
    double ring_min = 1e300;  // least distance to the ring: one axis at +-ring, the others free
    for (int a = 0; a < 3; ++a) {
      const auto& g = axes[a]->gap_sq;
      lo[a] = -ring;
      hi[a] = ring;
      while (lo[a] < 0 && g[static_cast<std::size_t>(lo[a] + rings_)] > bound()) ++lo[a];
      while (hi[a] > 0 && g[static_cast<std::size_t>(hi[a] + rings_)] > bound()) --hi[a];
      ring_min = std::min({ring_min, g[static_cast<std::size_t>(rings_ - ring)], g[static_cast<std::size_t>(rings_ + ring)]});
    }
    if (ring_min > bound()) break;
    for (std::int32_t dx = lo[0]; dx <= hi[0]; ++dx) {
      for (std::int32_t dy = lo[1]; dy <= hi[1]; ++dy) {
        const bool on_ring_xy = std::abs(dx) == ring || std::abs(dy) == ring;
        for (std::int32_t dz = lo[2]; dz <= hi[2]; ++dz) {
          // Only the ring's shell: the inside was visited by the rings before.
          if (!on_ring_xy && std::abs(dz) != ring) {
            dz = dz < ring ? std::max(dz, ring - 1) : dz;
            continue;
          }
          if (boxSq(dx, dy, dz) > bound()) continue;
          const std::int32_t slot = slotAt(static_cast<std::size_t>(dx) + r, static_cast<std::size_t>(dy) + r,
                                           static_cast<std::size_t>(dz) + r);
          if (slot < 0) continue;
          const char* block = reinterpret_cast<const char*>(pointsOf(slot) - 1);
          for (std::size_t line = 0; line < block_bytes; line += 64) __builtin_prefetch(block + line);
          batch[pending++] = Pending{slot, dx, dy, dz};
          if (pending == kBatch) flush();
        }
      }
    }
    flush();
  }

  const std::size_t n = params_.max_points_per_voxel;
  const std::size_t found = hood.found;
  std::sort(best, best + found, [](const Candidate& a, const Candidate& b) { return a.distance_sq < b.distance_sq; });
  for (std::size_t i = 0; i < found; ++i) {
    const Candidate& c = best[i];
    const float* xs = pointsOf(c.slot);
    const std::size_t p = c.index;
    neighbours.push_back(originOf(VoxelCoord{home.x + c.dx, home.y + c.dy, home.z + c.dz}) +
                         Eigen::Vector3d(xs[p], xs[n + p], xs[2 * n + p]));
    if (squared_distances != nullptr) squared_distances->push_back((neighbours.back() - p_map).squaredNorm());
  }
  return found;
}

}  // namespace duloc::core
