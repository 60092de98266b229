// fuseHeadSweeps: every head's points moved into `lidar` and merged by time.
#include "duloc/sim/world/fused_sweep.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "duloc/sim/world/lidar_simulator.hpp"
#include "duloc/sim/world/vlp16.hpp"

namespace duloc::sim {
namespace {

int headOfFrame(const std::string& frame_id) {
  for (std::size_t h = 0; h < kHeadFrames.size(); ++h) {
    if (frame_id == kHeadFrames[h]) return static_cast<int>(h);
  }
  throw std::invalid_argument("fuseHeadSweeps: no head publishes in frame '" + frame_id + "'");
}

}  // namespace

LidarSweep fuseHeadSweeps(const std::vector<LidarSweep>& head_sweeps, const VehicleRig& rig) {
  LidarSweep fused;
  fused.frame_id = "lidar";
  if (head_sweeps.empty()) return fused;
  StampNs stamp = head_sweeps.front().stamp;
  for (const LidarSweep& sweep : head_sweeps) {
    if (!sweep.points.empty()) stamp = std::min(stamp, sweep.stamp);
  }
  fused.stamp = stamp;
  for (const LidarSweep& sweep : head_sweeps) {
    const int head = headOfFrame(sweep.frame_id);
    const Eigen::Isometry3f T_lidar_head = vlp16::T_lidar_head(rig, head).cast<float>();
    const auto shift = static_cast<float>(toSeconds(sweep.stamp - stamp));
    const auto ring_offset = static_cast<std::uint16_t>(head * vlp16::kLasers);
    for (std::size_t i = 0; i < sweep.points.size(); ++i) {
      LidarPoint p = sweep.points[i];
      const Eigen::Vector3f p_lidar = T_lidar_head * Eigen::Vector3f(p.x, p.y, p.z);
      p.x = p_lidar.x();
      p.y = p_lidar.y();
      p.z = p_lidar.z();
      p.ring = static_cast<std::uint16_t>(p.ring + ring_offset);
      p.time += shift;
      fused.points.push_back(p);
      if (i < sweep.object_ids.size()) fused.object_ids.push_back(sweep.object_ids[i]);
    }
  }
  // Stable: at one instant head 0's point stays before head 1's, as the fused drivers gave them.
  std::vector<std::size_t> order(fused.points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&fused](std::size_t a, std::size_t b) {
    return fused.points[a].time < fused.points[b].time;
  });
  LidarSweep sorted;
  sorted.stamp = fused.stamp;
  sorted.frame_id = fused.frame_id;
  sorted.points.reserve(order.size());
  for (std::size_t i : order) sorted.points.push_back(fused.points[i]);
  if (fused.object_ids.size() == fused.points.size()) {
    for (std::size_t i : order) sorted.object_ids.push_back(fused.object_ids[i]);
  }
  return sorted;
}

}  // namespace duloc::sim
