// The coarse pose search on the prior map (see pose_search.hpp).
#include "duloc/core/pose_search.hpp"

#include <algorithm>
#include <cmath>

#include "duloc/core/point_to_plane.hpp"
#include "duloc/core/so3.hpp"

namespace duloc::core {
namespace {

/// The score of a candidate: points (a subsample of ~300) within 0.3 m of a prior-map plane, half
/// the search grid's step and more, so the candidate nearest the truth scores on walls too.
int priorInliers(const PriorMap& prior, const State& x, const std::vector<TimedPoint>& points) {
  int inliers = 0;
  const std::size_t stride = std::max<std::size_t>(1, points.size() / 300);
  for (std::size_t i = 0; i < points.size(); i += stride) {
    const Eigen::Vector3d p_map = pointInMap(x, points[i].p_lidar);
    if (const auto match = prior.findPlane(p_map)) {
      inliers += std::abs(match->plane.normal.dot(p_map - match->plane.point)) < 0.3 ? 1 : 0;
    }
  }
  return inliers;
}

}  // namespace

PoseSearchResult searchPose(const PriorMap& prior, const State& x,
                            const std::vector<TimedPoint>& points, double radius_m, double step_m) {
  PoseSearchResult result{x, priorInliers(prior, x, points), 0};
  result.start_score = result.score;
  const int reach = static_cast<int>(std::floor(radius_m / step_m));
  for (int k = -6; k <= 6; ++k) {
    for (int ix = -reach; ix <= reach; ++ix) {
      for (int iy = -reach; iy <= reach; ++iy) {
        if (step_m * std::hypot(ix, iy) > radius_m) continue;
        State candidate = x;
        candidate.R_map_imu = expSO3(Eigen::Vector3d(0.0, 0.0, 0.01 * k)) * x.R_map_imu;
        candidate.p_map_imu += Eigen::Vector3d(step_m * ix, step_m * iy, 0.0);
        const int score = priorInliers(prior, candidate, points);
        if (score > result.score) {
          result.state = candidate;
          result.score = score;
        }
      }
    }
  }
  return result;
}

}  // namespace duloc::core
