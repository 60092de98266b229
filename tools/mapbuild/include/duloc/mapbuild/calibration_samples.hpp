// The points the head calibration works on: a thinned copy of the survey's sweeps, each point
// in its own head's frame with the pose of that head's nominal mount in `map` at the point's
// time (the INS pose, held fixed). Kept in memory, so the calibration can rebuild its plane map
// as often as it likes without reading the bag again.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "duloc/common/sensor_data.hpp"
#include "duloc/common/trajectory.hpp"
#include "duloc/common/vehicle_calibration.hpp"

namespace duloc::mapbuild {

struct CalibrationSampleParams {
  int points_per_head = 1000;  ///< points kept per head and sweep, evenly by index [points]
  double min_range_m =
      2.0;  ///< closer points (the vehicle's own body, self-returns) are left out [m]
  double max_range_m =
      60.0;  ///< farther ones too: range noise, and few voxels hold a plane there [m]
  StampNs max_pose_gap_ns =
      100'000'000;  ///< longest gap between reference poses to interpolate over [ns]

  /// Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
};

/// One point of one head: p_map = T_map_nominal * (correction * p_head), relative to the
/// samples' origin (floats keep 0.1 mm within a few kilometres of it).
struct HeadSample {
  Eigen::Vector3f p_head = Eigen::Vector3f::Zero();  ///< in the head's frame [m]
  Eigen::Quaternionf q_map_nominal =
      Eigen::Quaternionf::Identity();  ///< the nominal mount's attitude in `map`
  Eigen::Vector3f t_map_nominal =
      Eigen::Vector3f::Zero();  ///< its position, relative to origin() [m]
  std::uint32_t sweep = 0;      ///< index of the sampled sweep
};

class CalibrationSamples {
 public:
  /// `calibration` holds the mounts the sweeps were fused with (their heads in ring order) and
  /// T_base_imu; `T_map_imu` (the INS) must outlive the samples.
  CalibrationSamples(const VehicleCalibration& calibration, const Trajectory& T_map_imu,
                     const CalibrationSampleParams& params = {});

  /// One fused sweep in `base`: head h's rings follow the earlier heads' rings (HeadFusion).
  void addSweep(const LidarSweep& sweep);

  std::size_t headCount() const { return heads_.size(); }
  const std::vector<HeadSample>& head(std::size_t h) const { return heads_.at(h); }
  std::size_t sweeps() const { return sweeps_; }
  std::size_t size() const;
  /// The point of `map` the samples' positions are relative to (the first reference pose) [m].
  const Eigen::Vector3d& origin() const { return origin_; }

 private:
  std::size_t headOfRing(std::uint16_t ring) const;

  CalibrationSampleParams params_;
  const Trajectory& T_map_imu_;
  std::vector<Eigen::Isometry3d> T_base_head_;  ///< the mounts the sweeps were fused with
  std::vector<std::uint16_t> ring_end_;         ///< per head: one past its last fused ring
  Eigen::Isometry3d T_imu_base_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  std::vector<std::vector<HeadSample>> heads_;
  std::size_t sweeps_ = 0;
};

}  // namespace duloc::mapbuild
