// Cached prior-map / local-map association of a sweep.
#include "duloc/core/sweep_matcher.hpp"

#include <cmath>

#include "duloc/core/local_map_plane.hpp"
#include "duloc/core/so3.hpp"

namespace duloc::core {

SweepMatcher::SweepMatcher(const EstimatorParams& params, const PriorMap* prior,
                           const LocalMap* local, const std::vector<TimedPoint>& points,
                           double prior_gate)
    : params_(params), prior_(prior), local_(local), points_(points), prior_gate_(prior_gate) {}

void SweepMatcher::lookUp(const State& x) {
  cache_.assign(points_.size(), Cached{});
  const bool use_local = local_ != nullptr && local_->size() > 0;
  Eigen::Vector3d p_next =
      points_.empty() ? Eigen::Vector3d::Zero() : pointInMap(x, points_[0].p_lidar);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Eigen::Vector3d p_map = p_next;
    if (i + 1 < points_.size()) {
      p_next = pointInMap(x, points_[i + 1].p_lidar);
      if (use_local) local_->prefetch(p_next);  // loads while this point is looked up
      if (prior_ != nullptr) prior_->prefetch(p_next);
    }
    Cached& cached = cache_[i];
    if (prior_ != nullptr) cached.prior = prior_->findPlane(p_map);
    if (use_local) {
      const std::size_t found =
          local_->nearest(p_map, static_cast<std::size_t>(params_.local_neighbours),
                          params_.local_max_neighbour_distance, neighbours_);
      if (found >= static_cast<std::size_t>(params_.local_neighbours)) {
        if (const auto fit = fitPlane(neighbours_, params_.local_plane)) {
          cached.local = fit->plane;
          cached.local_rms = fit->rms;
        }
      }
    }
  }
  associated_at_ = x;
  looked_up_ = true;
}

void SweepMatcher::associate(const State& x, std::vector<PlaneMatch>& matches) {
  const bool moved =
      !looked_up_ ||
      (x.p_map_imu - associated_at_.p_map_imu).norm() > params_.reassociate_translation ||
      logSO3(associated_at_.R_map_imu.transpose() * x.R_map_imu).norm() >
          params_.reassociate_rotation;
  if (moved) lookUp(x);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const Cached& cached = cache_[i];
    if (cached.prior) {
      const double distance =
          std::abs(pointToPlaneDistance(x, points_[i].p_lidar, cached.prior->plane));
      if (distance < prior_gate_) {
        const double thickness = cached.prior->thickness;
        matches.push_back(
            {points_[i].p_lidar, cached.prior->plane,
             std::sqrt(params_.prior_sigma * params_.prior_sigma + thickness * thickness),
             MapSource::kPrior, cached.prior->tile_tag});
      }
    }
    if (cached.local) {
      const double distance = std::abs(pointToPlaneDistance(x, points_[i].p_lidar, *cached.local));
      // FAST-LIO's test: far points may sit farther off their plane (1 - 0.9 |d| / sqrt(range) >
      // 0.9).
      const double range = points_[i].p_lidar.norm();
      if (distance < params_.local_gate &&
          1.0 - 0.9 * distance / std::sqrt(std::max(range, 1e-3)) > 0.9) {
        matches.push_back({points_[i].p_lidar, *cached.local,
                           std::sqrt(params_.local_sigma * params_.local_sigma +
                                     cached.local_rms * cached.local_rms),
                           MapSource::kLocal, -1});
      }
    }
  }
}

std::map<CellIndex, ChangeEvidence> SweepMatcher::changeEvidence(const State& x) const {
  std::map<CellIndex, ChangeEvidence> evidence;
  if (prior_ == nullptr || local_ == nullptr) return evidence;
  for (std::size_t i = 0; i < cache_.size(); ++i) {
    const Cached& cached = cache_[i];
    if (!cached.local) continue;
    const Eigen::Vector3d p_map = pointInMap(x, points_[i].p_lidar);
    if (std::abs(cached.local->normal.dot(p_map - cached.local->point)) >
        params_.local_plane.max_point_distance)
      continue;
    const CellIndex cell{static_cast<std::int32_t>(std::floor(p_map.x() / params_.evidence_cell)),
                         static_cast<std::int32_t>(std::floor(p_map.y() / params_.evidence_cell))};
    ChangeEvidence& e = evidence[cell];
    ++e.local_matched;
    const bool explained =
        cached.prior &&
        std::abs(cached.prior->plane.normal.dot(p_map - cached.prior->plane.point)) <
            3.0 * std::sqrt(params_.prior_sigma * params_.prior_sigma +
                            cached.prior->thickness * cached.prior->thickness);
    if (explained) continue;
    ++e.prior_unexplained;
    if (occupancy_ == nullptr || !occupancy_->occupied(p_map)) ++e.prior_unoccupied;
  }
  return evidence;
}

}  // namespace duloc::core
