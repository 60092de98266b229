// The local map's exact k-NN search. The home voxel settles a first bound (the k-th distance so
// far, or the radius); then rings of neighbours at Chebyshev distance 1, 2, ... are visited, each
// restricted per axis to the voxels the bound can still reach, until a ring lies wholly beyond it.
// The search is bound by memory latency: per query, the per-axis distances and block positions
// are tabulated once, each block of the index is looked up once, and a ring's occupied voxels are
// prefetched together before they are scanned.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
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

AxisTable axisTable(std::int32_t home, double q, double s, std::int32_t rings, std::int32_t reach,
                    int cell_shift) {
  AxisTable t;  // entries outside [-rings, rings] stay unset and unread
  const std::uint32_t u = VoxelIndex::biased(home);
  const auto home_block = static_cast<std::int32_t>(u >> VoxelIndex::kBlockBits);
  for (std::int32_t d = -rings; d <= rings; ++d) {
    const auto i = static_cast<std::size_t>(d + rings);
    const double gap = d > 0 ? d * s - q : (d < 0 ? q - (d + 1) * s : 0.0);
    t.gap_sq[i] = gap * gap;
    const std::uint32_t v =
        u + static_cast<std::uint32_t>(d);  // u >= rings: no wrap inside the limit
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
  std::uint32_t index;  ///< point in the voxel
  std::int32_t dx;      ///< the voxel is home + (dx, dy, dz)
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
    for (std::size_t i = 1; i < k; ++i)
      worst = best[i].distance_sq > best[worst].distance_sq ? i : worst;
    bound = best[worst].distance_sq;
  }
};

void LocalMap::initSearch() {
  rings_ = static_cast<std::int32_t>(std::ceil(params_.max_search_radius * inv_voxel_size_ - 1e-9));
  rings_ = std::clamp(rings_, 1, kMaxSearchRings);
}

/// One query's search state: the per-axis tables, the blocks looked up so far, the k best, and
/// the batch of voxels being prefetched.
class LocalMap::Search {
 public:
  Search(const LocalMap& map, const Eigen::Vector3d& p_map, std::size_t k, float radius_sq,
         Candidate* best)
      : map_(map),
        home_(map.coordOf(p_map)),
        q_(p_map - map.originOf(home_)),
        s_(map.params_.voxel_size),
        rings_(map.rings_),
        reach_((rings_ + kBlockEdge - 1) / kBlockEdge),
        block_width_(2 * reach_ + 1),
        hood_{best, k, 0, 0, radius_sq} {
    axes_[0] = axisTable(home_.x, q_.x(), s_, rings_, reach_, 2 * VoxelIndex::kBlockBits);
    axes_[1] = axisTable(home_.y, q_.y(), s_, rings_, reach_, VoxelIndex::kBlockBits);
    axes_[2] = axisTable(home_.z, q_.z(), s_, rings_, reach_, 0);
    home_block_[0] = VoxelIndex::biased(home_.x) >> VoxelIndex::kBlockBits;
    home_block_[1] = VoxelIndex::biased(home_.y) >> VoxelIndex::kBlockBits;
    home_block_[2] = VoxelIndex::biased(home_.z) >> VoxelIndex::kBlockBits;
    const auto blocks = static_cast<std::size_t>(block_width_ * block_width_ * block_width_);
    std::fill_n(looked_up_.begin(), blocks, false);
    std::fill_n(blocks_.begin(), blocks, nullptr);
  }

  /// The home voxel, then ring after ring until one lies beyond the bound. Returns how many found.
  std::size_t run() {
    const std::int32_t home_slot = slotAt(0, 0, 0);
    if (home_slot >= 0) scan({home_slot, 0, 0, 0});
    for (std::int32_t ring = 1; ring <= rings_ && visitRing(ring); ++ring) {
    }
    return hood_.found;
  }
  const VoxelKey& home() const { return home_; }

 private:
  struct Pending {
    std::int32_t slot, dx, dy, dz;
  };
  static constexpr std::size_t kBatch = 32;

  std::size_t at(std::int32_t d) const { return static_cast<std::size_t>(d + rings_); }
  double bound() const { return static_cast<double>(hood_.bound); }
  double boxSq(std::int32_t dx, std::int32_t dy, std::int32_t dz) const {
    return axes_[0].gap_sq[at(dx)] + axes_[1].gap_sq[at(dy)] + axes_[2].gap_sq[at(dz)];
  }

  /// The slot of voxel home + (dx, dy, dz), looking its block up on first use.
  std::int32_t slotAt(std::int32_t dx, std::int32_t dy, std::int32_t dz) {
    const std::int32_t bx = axes_[0].block[at(dx)];
    const std::int32_t by = axes_[1].block[at(dy)];
    const std::int32_t bz = axes_[2].block[at(dz)];
    const auto b = static_cast<std::size_t>((bx * block_width_ + by) * block_width_ + bz);
    if (!looked_up_[b]) {
      looked_up_[b] = true;
      blocks_[b] = map_.index_.block(
          VoxelIndex::packBlockKey(home_block_[0] + static_cast<std::uint32_t>(bx - reach_),
                                   home_block_[1] + static_cast<std::uint32_t>(by - reach_),
                                   home_block_[2] + static_cast<std::uint32_t>(bz - reach_)));
    }
    if (blocks_[b] == nullptr) return VoxelIndex::kNotFound;
    return blocks_[b]->slots[axes_[0].cell[at(dx)] | axes_[1].cell[at(dy)] | axes_[2].cell[at(dz)]];
  }

  /// Visits the voxels at Chebyshev distance `ring` the bound reaches; false once none can.
  bool visitRing(std::int32_t ring) {
    std::int32_t lo[3];
    std::int32_t hi[3];
    double ring_min =
        std::numeric_limits<double>::infinity();  // one axis at +-ring, the others free
    for (int a = 0; a < 3; ++a) {
      const auto& g = axes_[a].gap_sq;
      for (lo[a] = -ring; lo[a] < 0 && g[at(lo[a])] > bound(); ++lo[a]) {
      }
      for (hi[a] = ring; hi[a] > 0 && g[at(hi[a])] > bound(); --hi[a]) {
      }
      ring_min = std::min({ring_min, g[at(-ring)], g[at(ring)]});
    }
    if (ring_min > bound()) return false;
    for (std::int32_t dx = lo[0]; dx <= hi[0]; ++dx) {
      for (std::int32_t dy = lo[1]; dy <= hi[1]; ++dy) {
        if (std::abs(dx) == ring || std::abs(dy) == ring) {
          for (std::int32_t dz = lo[2]; dz <= hi[2]; ++dz) enqueue(dx, dy, dz);
        } else {  // inside the ring in x and y: only its top and bottom faces are new
          if (lo[2] == -ring) enqueue(dx, dy, -ring);
          if (hi[2] == ring) enqueue(dx, dy, ring);
        }
      }
    }
    flush();
    return true;
  }

  /// Starts loading an occupied voxel the bound reaches; scans the batch when it is full.
  void enqueue(std::int32_t dx, std::int32_t dy, std::int32_t dz) {
    if (boxSq(dx, dy, dz) > bound()) return;
    const std::int32_t slot = slotAt(dx, dy, dz);
    if (slot < 0) return;
    map_.prefetchSlot(slot);
    batch_[pending_++] = Pending{slot, dx, dy, dz};
    if (pending_ == kBatch) flush();
  }

  /// Scans the batch, skipping the voxels its earlier members have put out of reach.
  void flush() {
    for (std::size_t j = 0; j < pending_; ++j) {
      const Pending& p = batch_[j];
      if (boxSq(p.dx, p.dy, p.dz) <= bound()) scan(p);
    }
    pending_ = 0;
  }

  void scan(const Pending& p) {
    const Eigen::Vector3f q_local(static_cast<float>(q_.x() - p.dx * s_),
                                  static_cast<float>(q_.y() - p.dy * s_),
                                  static_cast<float>(q_.z() - p.dz * s_));
    const std::int32_t offset[3] = {p.dx, p.dy, p.dz};
    map_.scanVoxel(p.slot, offset, q_local, hood_);
  }

  const LocalMap& map_;
  const VoxelKey home_;
  const Eigen::Vector3d q_;  ///< query relative to the home voxel's origin, in [0, voxel_size)^3
  const double s_;
  const std::int32_t rings_;
  const std::int32_t reach_;  ///< blocks the rings can reach on either side of the home block
  const std::int32_t block_width_;
  AxisTable axes_[3];
  std::uint32_t home_block_[3];
  std::array<const VoxelIndex::Block*, kMaxBlockWidth * kMaxBlockWidth * kMaxBlockWidth> blocks_;
  std::array<bool, kMaxBlockWidth * kMaxBlockWidth * kMaxBlockWidth> looked_up_;
  Neighbourhood hood_;
  Pending batch_[kBatch];
  std::size_t pending_ = 0;
};

void LocalMap::scanVoxel(std::int32_t slot, const std::int32_t (&offset)[3],
                         const Eigen::Vector3f& q_local, Neighbourhood& hood) const {
  const std::uint32_t count = countOf(slot);
  const float* xyz = pointsOf(slot);
  constexpr std::uint32_t kChunk = 32;
  float d2[kChunk];
  // A local copy: the compiler keeps it in registers, where stores into hood.best would otherwise
  // make it reload the bound from memory for every point.
  Neighbourhood local = hood;
  for (std::uint32_t base = 0; base < count; base += kChunk) {
    const std::uint32_t m = std::min(kChunk, count - base);
    for (std::uint32_t i = 0; i < m; ++i) {
      const float* p = xyz + 3 * (base + i);
      const float dx = p[0] - q_local.x();
      const float dy = p[1] - q_local.y();
      const float dz = p[2] - q_local.z();
      d2[i] = dx * dx + dy * dy + dz * dz;
    }
    for (std::uint32_t i = 0; i < m; ++i) {
      if (local.accepts(d2[i]))
        local.add(Candidate{d2[i], slot, base + i, offset[0], offset[1], offset[2]});
    }
  }
  hood = local;
}

namespace {

void requireK(std::size_t k) {
  if (k > LocalMap::kMaxNeighbours) {
    throw std::invalid_argument("LocalMap::nearest: k = " + std::to_string(k) +
                                " exceeds kMaxNeighbours");
  }
}

}  // namespace

std::size_t LocalMap::search(const Eigen::Vector3d& p_map, std::size_t k, double max_distance,
                             Eigen::Vector3d* out, double* squared_distances) const {
  const double radius = std::min(max_distance, params_.max_search_radius);
  if (k == 0 || !(radius > 0.0) || index_.size() == 0 || !inSearchGrid(p_map)) return 0;
  Candidate best[kMaxNeighbours];
  Search search(*this, p_map, k, static_cast<float>(radius * radius), best);
  const std::size_t found = search.run();
  std::sort(best, best + found,
            [](const Candidate& a, const Candidate& b) { return a.distance_sq < b.distance_sq; });
  const VoxelKey& home = search.home();
  for (std::size_t i = 0; i < found; ++i) {
    const Candidate& c = best[i];
    const float* p = pointsOf(c.slot) + 3 * c.index;
    out[i] = originOf(VoxelKey{home.x + c.dx, home.y + c.dy, home.z + c.dz}) +
             Eigen::Vector3d(p[0], p[1], p[2]);
    if (squared_distances != nullptr) squared_distances[i] = (out[i] - p_map).squaredNorm();
  }
  return found;
}

std::size_t LocalMap::nearest(const Eigen::Vector3d& p_map, std::size_t k, double max_distance,
                              std::vector<Eigen::Vector3d>& neighbours,
                              std::vector<double>* squared_distances) const {
  requireK(k);
  neighbours.resize(k);
  if (squared_distances != nullptr) squared_distances->resize(k);
  const std::size_t found =
      search(p_map, k, max_distance, neighbours.data(),
             squared_distances != nullptr ? squared_distances->data() : nullptr);
  neighbours.resize(found);
  if (squared_distances != nullptr) squared_distances->resize(found);
  return found;
}

}  // namespace duloc::core
