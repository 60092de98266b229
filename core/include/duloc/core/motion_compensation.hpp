// FAST-LIO style motion compensation: the filter's states over a sweep are kept, and each point is
// moved, by its own capture time, into the `lidar` frame at the sweep's end (paper Sec. III-E).
#pragma once

#include <vector>

#include "duloc/common/time.hpp"
#include "duloc/core/process_model.hpp"
#include "duloc/core/state.hpp"
#include "duloc/core/sweep_preprocessing.hpp"

namespace duloc::core {

/// Filter states (after each propagation / IMU update) in time order.
class StateHistory {
 public:
  struct Entry {
    StampNs stamp = 0;
    State state;
    PropagationMode mode = PropagationMode::kImu;  ///< how the state moves on from here
  };

  void push(StampNs stamp, const State& state, PropagationMode mode);
  /// Forgets entries older than `stamp`, keeping the last one before it (the interpolation anchor).
  void dropBefore(StampNs stamp);
  bool empty() const { return entries_.empty(); }
  const std::vector<Entry>& entries() const { return entries_; }

  /// T_map_imu at `stamp`, predicted from the latest entry at or before it (or the first entry).
  Eigen::Isometry3d poseAt(StampNs stamp) const;

 private:
  std::vector<Entry> entries_;
};

/// p_L(t_e) = T_imu_lidar^-1 T_map_imu(t_e)^-1 T_map_imu(t_j) T_imu_lidar p_L(t_j) for every point.
void deskewToSweepEnd(std::vector<TimedPoint>& points, StampNs sweep_stamp, StampNs end_stamp,
                      const StateHistory& history, const Eigen::Isometry3d& T_imu_lidar);

}  // namespace duloc::core
