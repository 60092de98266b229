// Association of one deskewed sweep with the prior map and the local map, as the iterated update
// asks for it (eqs. (6)-(7)): planes are looked up again only when the iterate has moved enough,
// otherwise the cached planes are reused with the new residuals. Also gathers the per-cell
// evidence that the prior map no longer explains what the local map does (map change).
#pragma once

#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "duloc/core/estimator_params.hpp"
#include "duloc/core/iterated_update.hpp"
#include "duloc/core/local_map.hpp"
#include "duloc/core/map_occupancy.hpp"
#include "duloc/core/prior_map.hpp"
#include "duloc/core/sweep_preprocessing.hpp"

namespace duloc::core {

/// Per evidence cell: how many matched points the local map explained, how many of those the prior
/// map's planes did not, and how many of those lie where the prior map holds no point at all (what
/// the map never had: with no occupancy grid given, every unexplained point).
struct ChangeEvidence {
  int local_matched = 0;
  int prior_unexplained = 0;
  int prior_unoccupied = 0;
};
using CellIndex = std::pair<std::int32_t, std::int32_t>;

class SweepMatcher {
 public:
  /// Either map may be null (mode lio: no prior map; mode map or the first sweep: no local map).
  SweepMatcher(const EstimatorParams& params, const PriorMap* prior, const LocalMap* local,
               const std::vector<TimedPoint>& points, double prior_gate);

  /// Where the prior map holds points (for the change evidence); may be null.
  void setOccupancy(const MapOccupancy* occupancy) { occupancy_ = occupancy; }

  /// The AssociateFunction of iteratedUpdate().
  void associate(const State& x, std::vector<PlaneMatch>& matches);

  /// Evidence at the last association.
  std::map<CellIndex, ChangeEvidence> changeEvidence(const State& x) const;

 private:
  struct Cached {
    std::optional<PriorMatch> prior;
    std::optional<MapPlane> local;
    double local_rms = 0.0;
  };
  void lookUp(const State& x);

  const EstimatorParams& params_;
  const PriorMap* prior_;
  const LocalMap* local_;
  const std::vector<TimedPoint>& points_;
  double prior_gate_;
  const MapOccupancy* occupancy_ = nullptr;
  std::vector<Cached> cache_;
  bool looked_up_ = false;
  State associated_at_;
  std::vector<Eigen::Vector3d> neighbours_;
};

}  // namespace duloc::core
