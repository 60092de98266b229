// State history and per-point deskewing.
#include "duloc/core/motion_compensation.hpp"

#include <algorithm>

namespace duloc::core {

void StateHistory::push(StampNs stamp, const State& state, PropagationMode mode) {
  if (!entries_.empty() && stamp < entries_.back().stamp) return;  // never out of order
  if (!entries_.empty() && stamp == entries_.back().stamp) {
    entries_.back() = {stamp, state, mode};
    return;
  }
  entries_.push_back({stamp, state, mode});
}

void StateHistory::dropBefore(StampNs stamp) {
  const auto first_after = std::upper_bound(entries_.begin(), entries_.end(), stamp,
                                            [](StampNs t, const Entry& e) { return t < e.stamp; });
  if (first_after == entries_.begin()) return;
  entries_.erase(entries_.begin(), std::prev(first_after));
}

Eigen::Isometry3d StateHistory::poseAt(StampNs stamp) const {
  auto it = std::upper_bound(entries_.begin(), entries_.end(), stamp,
                             [](StampNs t, const Entry& e) { return t < e.stamp; });
  const Entry& anchor = it == entries_.begin() ? *it : *std::prev(it);
  const State x = predictState(anchor.state, toSeconds(stamp - anchor.stamp), anchor.mode);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = x.R_map_imu;
  T.translation() = x.p_map_imu;
  return T;
}

void deskewToSweepEnd(std::vector<TimedPoint>& points, StampNs sweep_stamp, StampNs end_stamp,
                      const StateHistory& history, const Eigen::Isometry3d& T_imu_lidar) {
  if (history.empty()) return;
  const Eigen::Isometry3d T_end_inverse = (history.poseAt(end_stamp) * T_imu_lidar).inverse();
  for (TimedPoint& point : points) {
    const StampNs stamp = sweep_stamp + fromSeconds(point.time);
    const Eigen::Isometry3d T_map_lidar_j = history.poseAt(stamp) * T_imu_lidar;
    point.p_lidar = T_end_inverse * (T_map_lidar_j * point.p_lidar);
    point.time = toSeconds(end_stamp - sweep_stamp);
  }
}

}  // namespace duloc::core
