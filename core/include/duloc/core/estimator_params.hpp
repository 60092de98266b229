// Every setting of the DuLoc estimator, with its default and unit. Filled from YAML or the command
// line at the edge (agent), validated once.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "duloc/core/head_calibrator.hpp"
#include "duloc/core/imu_measurement.hpp"
#include "duloc/core/imu_noise_estimator.hpp"
#include "duloc/core/iterated_update.hpp"
#include "duloc/core/local_map.hpp"
#include "duloc/core/local_map_plane.hpp"
#include "duloc/core/match_mode.hpp"
#include "duloc/core/prior_map.hpp"
#include "duloc/core/process_model.hpp"
#include "duloc/core/sweep_preprocessing.hpp"

namespace duloc::core {

/// One standard deviation of the initial uncertainty of each state block.
struct InitialUncertainty {
  double position = 0.5;           ///< [m]
  double yaw = 0.035;              ///< [rad] (2 deg)
  double roll_pitch = 0.02;        ///< [rad]
  double velocity = 0.3;           ///< [m/s]
  double angular_velocity = 0.05;  ///< [rad/s]
  double acceleration = 0.5;       ///< [m/s^2]
  double gyro_bias = 0.005;        ///< [rad/s]
  double accel_bias = 0.1;         ///< [m/s^2]
  double gravity = 0.005;          ///< [rad] of direction
  double extrinsic_rotation =
      0.005;  ///< [rad] roll and pitch of the LiDAR (base) frame in the IMU's
  /// [rad] The extrinsic's yaw (about base z) is held near the drawing's: gravity observes only the
  /// tilt, and the yaw trades against the IMU's own yaw with the lever arm, which only the IMU's
  /// accelerations tell apart; estimated, it wandered to 18 deg on one realistic vehicle and took
  /// the reported IMU position 0.2 m sideways with it (docs/ESTIMATOR.md).
  double extrinsic_yaw = 1e-4;
  /// [m] The lever arm is held near the drawing's: on a vehicle that hardly pitches or rolls it is
  /// barely observable, and an estimate wanders with the reported IMU position (measured:
  /// docs/BENCHMARKS.md). A larger value lets the filter estimate it.
  double extrinsic_translation = 1e-4;
};

struct EstimatorParams {
  MatchMode mode = MatchMode::kDual;
  /// Nominal LiDAR pose in the IMU frame (the config's extrinsic; the filter refines it).
  Eigen::Isometry3d T_imu_lidar = Eigen::Isometry3d(Eigen::Translation3d(-0.6, 0.2, 0.35));
  double gravity = 9.80665;    ///< [m/s^2]
  double imu_timeout = 0.025;  ///< [s] without IMU: the constant-velocity model takes over
  double cv_step = 0.01;       ///< [s] the 100 Hz timer of the CV model (eq. (5))
  double late_imu_tolerance =
      0.005;  ///< [s] a sample this much older than the filter is still used
  double late_sweep_tolerance =
      0.05;  ///< [s] a sweep ending this much before the filter time is still used
  ProcessNoise process;
  ImuMeasurementParams imu;
  /// The IMU's noise measured from its readings (vibration), never below imu's datasheet figures.
  ImuNoiseEstimatorParams imu_noise;
  IteratedUpdateParams update;  ///< the LiDAR update
  PreprocessParams preprocess;
  InitialUncertainty initial;
  int initial_refine_iterations =
      15;  ///< iterations of the first, prior-map refinement of the start pose
  /// The start pose is searched on the prior map within this horizontal radius of the rough pose
  /// (a coarse GNSS or an operator is off by up to ~1 m) on a grid of this step, with yaw offsets
  /// of up to +-0.06 rad, before the refinement.
  double initial_search_radius = 1.6;  ///< [m]
  double initial_search_step = 0.4;    ///< [m]
  /// After a LiDAR gap (a blackout the IMU alone bridged) the first sweep searches the pose again,
  /// within a radius growing with the gap (dead reckoning drifts metres in ten seconds).
  double recovery_gap_s = 2.0;         ///< [s] gaps longer than this search
  double recovery_radius_per_s = 0.4;  ///< [m/s] search radius per second of gap
  double recovery_max_radius = 6.0;    ///< [m]
  double recovery_step = 0.5;          ///< [m] grid of the search

  double prior_sigma =
      0.04;  ///< [m] point-to-plane std against the prior map (plus plane thickness)
  /// [m] ... against the local map: looser than the prior map's, so that the static prior map pins
  /// the absolute pose and the local map cannot lock in an error it was built with.
  double local_sigma = 0.08;
  double prior_gate = 0.8;                    ///< [m] larger prior-map distances are not associated
  double local_gate = 0.5;                    ///< [m] ... local-map distances
  int local_neighbours = 5;                   ///< k of the local plane fit (FAST-LIO)
  double local_max_neighbour_distance = 0.7;  ///< [m] farther neighbours make no plane
  LocalMapParams local_map;
  /// The fused sweep's heads (ring ranges, nominal mounts): from vehicle.yaml at the edge. Empty
  /// (a bag's single fused /lidar/points): no head calibration.
  std::vector<HeadMount> heads;
  HeadCalibrationParams
      head_calibration;        ///< each head's mount refined online against the prior map
  PlaneFitParams local_plane;  ///< a neighbour 0.1 m off the fitted plane rejects it
  double reassociate_translation = 0.10;  ///< [m] iterate moved more: associate again
  double reassociate_rotation = 0.010;    ///< [rad]
  double evidence_cell = 10.0;  ///< [m] grid of the map-change evidence (sub-cells of the tiles)

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

}  // namespace duloc::core
