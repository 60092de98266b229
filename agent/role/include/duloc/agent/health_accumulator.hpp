// Turns the agent's per-sweep and per-sample events into the 1 Hz VehicleHealth report: means of
// the filter's health signals since the last report, the smallest degeneracy eigenvalue, sensor
// rates (counted by core::HealthMonitor), estimator time per sweep, pose jumps, counters, the tile
// versions in use and the per-tile map-change evidence (the estimator's evidence cells mapped
// onto the manifest's tile grid).
#pragma once

#include <duloc/wire/gen/fleet.h>

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "duloc/core/arrival_rate.hpp"
#include "duloc/core/estimator.hpp"
#include "duloc/core/health_classifier.hpp"
#include "duloc/core/map_check.hpp"

namespace duloc::agent {

struct HealthAccumulatorParams {
  double evidence_cell_m =
      10.0;  ///< [m] grid of core::SweepReport::change_evidence (EstimatorParams::evidence_cell)
};

/// What one used sweep contributes (besides the core report).
struct SweepHealth {
  double frame_ms = 0.0;          ///< [ms] estimator time of the sweep
  double latency_ms = 0.0;        ///< [ms] sweep end (its last point) to the pose being out
  double position_sigma_m = 0.0;  ///< sqrt of the largest eigenvalue of the position covariance
  double yaw_sigma_rad = 0.0;
  core::MapCheckResult map_check;
};

/// Tile versions the vehicle localizes against.
struct TileUsage {
  std::uint64_t manifest_version = 0;
  double tile_size_m = 50.0;  ///< [m]
  std::vector<msg::TileInUse> tiles;
};

class HealthAccumulator {
 public:
  HealthAccumulator(std::string vehicle_id, msg::LocalizationMode mode,
                    const HealthAccumulatorParams& params = {});

  void onSweep(const core::SweepReport& report, const SweepHealth& health);
  /// Every 100 Hz pose: pose jumps beyond a constant-velocity prediction, CV poses.
  void onPose(StampNs stamp, const Eigen::Vector3d& p_map_imu, bool constant_velocity);
  void setBadInput(std::uint64_t total) { bad_input_ = total; }
  void setTiles(TileUsage usage) { tiles_ = std::move(usage); }

  /// The report for [previous report, now) with the verdict and sensor rates at `now`; starts the
  /// next interval.
  msg::VehicleHealth report(StampNs now, const core::HealthVerdict& verdict,
                            const core::SensorRates& rates);

 private:
  std::string vehicle_id_;
  msg::LocalizationMode mode_;
  HealthAccumulatorParams params_;
  std::uint64_t seq_ = 0;
  std::uint64_t bad_input_ = 0;
  std::uint64_t cv_poses_ = 0;
  TileUsage tiles_;
  SweepHealth last_;
  // The interval since the last report.
  struct Interval {
    std::uint32_t sweeps = 0;
    double prior_matches = 0.0, local_matches = 0.0;
    double prior_inlier_ratio = 0.0, local_inlier_ratio = 0.0;
    double prior_rms = 0.0, local_rms = 0.0, iterations = 0.0;
    double min_eig = 0.0;
    double position_sigma = 0.0, yaw_sigma = 0.0;
    double max_jump = 0.0;
    std::vector<double> frame_ms, latency_ms;
    std::map<std::pair<std::int32_t, std::int32_t>, core::ChangeEvidence> evidence;
  } interval_;
  // Pose-jump tracking.
  int poses_seen_ = 0;
  Eigen::Vector3d p_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_prev2_ = Eigen::Vector3d::Zero();
};

/// Per-tile evidence from evidence cells of `cell_m` on the tile grid of `tile_size_m`, sorted by
/// tile name (a cell goes to the tile holding its centre), each cell with points one sub-cell of
/// its tile. "Unexplained" is core::ChangeEvidence::prior_unoccupied: neither a prior-map plane nor
/// a prior-map point accounts for the point.
std::vector<msg::TileChangeEvidence> tileEvidence(
    const std::map<std::pair<std::int32_t, std::int32_t>, core::ChangeEvidence>& cells,
    double cell_m, double tile_size_m);

}  // namespace duloc::agent
