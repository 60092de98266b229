// Runs the estimator over a stream of sensor frames (a bag, the simulator) as the vehicle would
// live: frames in arrival order, a 100 Hz pose stream that never waits for a sweep or the IMU,
// per-sweep health, and the processing time of every sweep.
#pragma once

#include <optional>
#include <vector>

#include "duloc/common/logger.hpp"
#include "duloc/common/sensor_data.hpp"
#include "duloc/core/estimator.hpp"

namespace duloc::agent {

struct RunOptions {
  core::EstimatorParams estimator;
  std::optional<InitialPose> initial_pose;  ///< overrides the stream's /initialpose
  double output_rate_hz = 100.0;            ///< [Hz] of the pose stream
};

struct RunSummary {
  std::vector<StampedPose> poses;           ///< T_map_imu at output_rate_hz from the start of tracking
  std::vector<double> sweep_ms;             ///< processing time per used sweep, wall clock [ms]
  std::vector<double> sweep_cpu_ms;         ///< the same in CPU time of the thread [ms] (load-independent)
  double imu_ms_total = 0.0;                ///< wall time in the IMU update and propagation, all samples [ms]
  std::size_t imu_samples = 0;              ///< IMU samples given to the estimator
  std::vector<core::SweepReport> reports;   ///< per used sweep (points cleared)
  std::size_t cv_poses = 0;                 ///< poses predicted by the constant-velocity model
  std::size_t non_finite_points = 0;
  std::size_t empty_sweeps = 0;
};

/// The estimator's cost per 10 Hz sensor period [ms]: its mean CPU per used sweep plus the wall
/// time of the IMU samples per sweep (a thread-CPU clock read costs ~1 us here, a tenth of an IMU
/// update, so the IMU path is timed on the steady clock). 0 before the first sweep.
double estimatorMsPerPeriod(const RunSummary& summary);
/// [ms] mean wall time of one IMU sample in the estimator; 0 before the first.
double imuMsMean(const RunSummary& summary);

class LocalizationRun {
 public:
  LocalizationRun(const RunOptions& options, const core::PriorMap* prior, Logger logger = {});

  /// Where the prior map holds points, for the map-change evidence (see core::Estimator).
  void setMapOccupancy(const core::MapOccupancy* occupancy) { estimator_.setMapOccupancy(occupancy); }

  /// Consumes the source to its end.
  void run(SensorSource& source);
  /// One frame (for live sources driven from outside).
  void process(const SensorFrame& frame);

  const RunSummary& summary() const { return summary_; }
  const core::Estimator& estimator() const { return estimator_; }

 private:
  void emitPosesUntil(StampNs arrival);
  void onSweep(const LidarSweep& sweep);

  RunOptions options_;
  core::Estimator estimator_;
  Logger logger_;
  RunSummary summary_;
  StampNs next_tick_ = 0;
  StampNs tick_period_ = 10'000'000;
  bool have_initial_pose_ = false;
};

}  // namespace duloc::agent
