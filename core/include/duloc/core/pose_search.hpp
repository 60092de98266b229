// A coarse search of the pose on the prior map: yaw offsets of up to +-0.06 rad and positions on a
// grid within a radius, scored by how many of the sweep's points lie on a prior-map plane. It
// brings a pose from metres off to within the iterated update's reach: at the start (a rough
// GNSS or operator pose) and after a LiDAR outage the IMU alone bridged.
#pragma once

#include <vector>

#include "duloc/core/prior_map.hpp"
#include "duloc/core/state.hpp"
#include "duloc/core/sweep_preprocessing.hpp"

namespace duloc::core {

struct PoseSearchResult {
  State state;    ///< the best candidate (x itself if none scored higher)
  int score = 0;  ///< its points within 0.3 m of a prior-map plane (of a ~300-point subsample)
  int start_score = 0;  ///< the same for x
};

/// The candidate around x the prior map explains best; points in the `lidar` frame at x's time.
PoseSearchResult searchPose(const PriorMap& prior, const State& x,
                            const std::vector<TimedPoint>& points, double radius_m, double step_m);

}  // namespace duloc::core
