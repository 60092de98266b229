// Thinning the fused sweeps into per-head samples with their nominal mounts' poses.
#include "duloc/mapbuild/calibration_samples.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "duloc/mapbuild/pose_cache.hpp"

namespace duloc::mapbuild {

void CalibrationSampleParams::validate() const {
  if (points_per_head < 1)
    throw std::invalid_argument("CalibrationSampleParams.points_per_head must be >= 1");
  if (!(min_range_m >= 0.0) || !(max_range_m > min_range_m)) {
    throw std::invalid_argument(
        "CalibrationSampleParams: need 0 <= min_range_m < max_range_m, got " +
        std::to_string(min_range_m) + " and " + std::to_string(max_range_m));
  }
  if (max_pose_gap_ns <= 0)
    throw std::invalid_argument("CalibrationSampleParams.max_pose_gap_ns must be > 0");
}

CalibrationSamples::CalibrationSamples(const VehicleCalibration& calibration,
                                       const Trajectory& T_map_imu,
                                       const CalibrationSampleParams& params)
    : params_(params), T_map_imu_(T_map_imu), T_imu_base_(calibration.T_imu_base()) {
  params_.validate();
  if (calibration.heads.empty())
    throw std::invalid_argument("CalibrationSamples: the calibration has no heads");
  std::uint16_t rings = 0;
  for (const LidarHeadCalibration& head : calibration.heads) {
    rings = static_cast<std::uint16_t>(rings + head.rings);
    ring_end_.push_back(rings);
    T_base_head_.push_back(head.T_base_head);
  }
  heads_.resize(calibration.heads.size());
  if (!T_map_imu.empty()) origin_ = T_map_imu.poses().front().position;
}

std::size_t CalibrationSamples::headOfRing(std::uint16_t ring) const {
  for (std::size_t h = 0; h < ring_end_.size(); ++h) {
    if (ring < ring_end_[h]) return h;
  }
  return ring_end_.size();
}

std::size_t CalibrationSamples::size() const {
  std::size_t n = 0;
  for (const std::vector<HeadSample>& head : heads_) n += head.size();
  return n;
}

void CalibrationSamples::addSweep(const LidarSweep& sweep) {
  const std::size_t n_heads = heads_.size();
  std::vector<std::size_t> count(n_heads + 1, 0);
  for (const LidarPoint& point : sweep.points) ++count[headOfRing(point.ring)];
  std::vector<std::size_t> stride(n_heads, 1);
  for (std::size_t h = 0; h < n_heads; ++h) {
    stride[h] =
        std::max<std::size_t>(1, count[h] / static_cast<std::size_t>(params_.points_per_head));
  }
  std::vector<PoseCache> poses;
  std::vector<Eigen::Isometry3d> T_head_base;
  for (std::size_t h = 0; h < n_heads; ++h) {
    poses.emplace_back(T_map_imu_, T_imu_base_ * T_base_head_[h], params_.max_pose_gap_ns);
    T_head_base.push_back(T_base_head_[h].inverse());
  }
  std::vector<std::size_t> seen(n_heads, 0);
  const auto sweep_index = static_cast<std::uint32_t>(sweeps_);
  for (const LidarPoint& point : sweep.points) {
    const std::size_t h = headOfRing(point.ring);
    if (h >= n_heads || seen[h]++ % stride[h] != 0) continue;
    const Eigen::Vector3d p_head = T_head_base[h] * Eigen::Vector3d(point.x, point.y, point.z);
    const double range = p_head.norm();
    if (range < params_.min_range_m || range > params_.max_range_m) continue;
    const Eigen::Isometry3d* T_map_nominal =
        poses[h].at(sweep.stamp + fromSeconds(static_cast<double>(point.time)));
    if (T_map_nominal == nullptr) continue;
    HeadSample sample;
    sample.p_head = p_head.cast<float>();
    sample.q_map_nominal = Eigen::Quaterniond(T_map_nominal->linear()).cast<float>();
    sample.t_map_nominal = (T_map_nominal->translation() - origin_).cast<float>();
    sample.sweep = sweep_index;
    heads_[h].push_back(sample);
  }
  ++sweeps_;
}

}  // namespace duloc::mapbuild
