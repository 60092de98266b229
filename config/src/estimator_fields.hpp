// The one list of estimator.yaml's keys: every field of core::EstimatorParams with its check and
// unit, visited by the reader and the writer alike, so the two cannot disagree. Private to
// duloc_config.
#pragma once

#include "duloc/core/estimator_params.hpp"
#include "yaml_map.hpp"

namespace duloc::config {

/// V has section(key, comment, fn), number(key, double&, Check, comment),
/// count(key, integral&, min, max, comment), numbers(key, double*, n, Check, comment),
/// flag(key, bool&, comment), mode(key, MatchMode&, comment) and transform(key, Isometry3d&,
/// comment).
template <class V>
void visitEstimatorFields(V& v, core::EstimatorParams& p) {
  using C = Check;
  v.mode("mode", p.mode,
         "dual (prior + local map, eq. (7)), lio (local map only), map (prior map only)");
  v.transform(
      "T_imu_lidar", p.T_imu_lidar,
      "nominal fused-LiDAR (base) pose in the IMU frame; the agent sets it from vehicle.yaml");
  v.number("gravity", p.gravity, C::kPositive, "[m/s^2]");
  v.number("imu_timeout", p.imu_timeout, C::kPositive,
           "[s] without IMU: the constant-velocity model takes over");
  v.number("cv_step", p.cv_step, C::kPositive,
           "[s] timer of the constant-velocity model (eq. (5))");
  v.number("late_imu_tolerance", p.late_imu_tolerance, C::kNonNegative,
           "[s] an older IMU sample is still used");
  v.number("late_sweep_tolerance", p.late_sweep_tolerance, C::kNonNegative,
           "[s] a sweep ending this much before the filter time is still used");
  v.section("process", "continuous-time process noise densities (eq. (2))", [&] {
    v.number("angular_velocity_walk", p.process.angular_velocity_walk, C::kNonNegative,
             "[rad/s^2/sqrt(Hz)]");
    v.number("acceleration_walk", p.process.acceleration_walk, C::kNonNegative, "[m/s^3/sqrt(Hz)]");
    v.number("gyro_bias_walk", p.process.gyro_bias_walk, C::kNonNegative,
             "[rad/s^2/sqrt(Hz)]; the agent sets it from vehicle.yaml's gyro_bias_random_walk");
    v.number("accel_bias_walk", p.process.accel_bias_walk, C::kNonNegative,
             "[m/s^3/sqrt(Hz)]; the agent sets it from vehicle.yaml's accel_bias_random_walk");
    v.number("cv_velocity_walk", p.process.cv_velocity_walk, C::kNonNegative,
             "[m/s^2/sqrt(Hz)] CV mode only");
    v.number("cv_angular_velocity_walk", p.process.cv_angular_velocity_walk, C::kNonNegative,
             "[rad/s^2/sqrt(Hz)] CV mode only");
  });
  v.section("imu", "the IMU as a measurement (eqs. (8)-(12))", [&] {
    v.number(
        "gyro_noise", p.imu.gyro_noise, C::kPositive,
        "[rad/s] std of one reading; the agent sets it from vehicle.yaml (density * sqrt(rate))");
    v.number("accel_noise", p.imu.accel_noise, C::kPositive,
             "[m/s^2] std of one reading; likewise");
    v.number("gyro_saturation", p.imu.gyro_saturation, C::kPositive,
             "[rad/s] readings at or beyond are dropped");
    v.number("accel_saturation", p.imu.accel_saturation, C::kPositive, "[m/s^2]");
    v.number("chi2_gate", p.imu.chi2_gate, C::kPositive,
             "normalised innovation above it: a glitch, rejected");
  });
  v.section("imu_noise",
            "the IMU's noise measured from its readings (vibration); never below imu's", [&] {
              v.flag("enabled", p.imu_noise.enabled, "false: the datasheet figures alone");
              v.number("mean_time_s", p.imu_noise.mean_time_s, C::kPositive,
                       "[s] running mean (high-pass corner ~0.8 Hz)");
              v.number("variance_time_s", p.imu_noise.variance_time_s, C::kPositive,
                       "[s] variance average");
              v.number("max_gap_s", p.imu_noise.max_gap_s, C::kPositive,
                       "[s] a longer gap restarts the running mean");
            });
  v.section("head_calibration", "each head's mount refined online against the prior map", [&] {
    auto& h = p.head_calibration;
    v.flag("enabled", h.enabled, "false: vehicle.yaml's nominal head mounts as they are");
    v.count("period_sweeps", h.period_sweeps, 1, 1000, "a calibration step every n-th sweep");
    v.number("forgetting", h.forgetting, C::kPositive, "weight of the past per step, (0, 1]");
    v.number("prior_rotation", h.prior_rotation, C::kPositive,
             "[rad] 1 sigma per axis of the build tolerance");
    v.number("prior_translation", h.prior_translation, C::kPositive,
             "[m] 1 sigma per axis (when estimated)");
    v.flag("estimate_translation", h.estimate_translation,
           "also the heads' translations (common part unobservable)");
    v.number("gate", h.gate, C::kPositive,
             "[m] farther points from their prior-map plane are not used");
    v.count("min_points", h.min_points, 6, 1000000,
            "per head and step; fewer: the step is skipped");
    v.number("max_rotation", h.max_rotation, C::kPositive, "[rad] a larger correction is refused");
    v.number("max_translation", h.max_translation, C::kPositive,
             "[m] a larger correction is refused");
  });
  v.section("update", "the iterated LiDAR update (eq. (7))", [&] {
    v.count("max_iterations", p.update.max_iterations, 1, 100, "re-associations per sweep");
    v.number("converged_rotation", p.update.converged_rotation, C::kPositive,
             "[rad] step below this: converged");
    v.number("converged_translation", p.update.converged_translation, C::kPositive,
             "[m] ... and below this");
    v.numbers("huber_k", p.update.huber_k, 2, C::kPositive,
              "[sigmas] Huber threshold: prior map, local map");
  });
  v.section("preprocess", "the sweep before the update", [&] {
    v.number("min_range", p.preprocess.min_range, C::kNonNegative,
             "[m] nearer returns are dropped");
    v.number("max_range", p.preprocess.max_range, C::kPositive, "[m]");
    v.number("voxel_size", p.preprocess.voxel_size, C::kPositive,
             "[m] one point per voxel of this edge");
    v.count("max_points", p.preprocess.max_points, 0, 10000000,
            "soft point budget per sweep; 0: none");
    v.number("max_voxel_size", p.preprocess.max_voxel_size, C::kPositive,
             "[m] the budget's largest voxel edge");
  });
  v.section("initial", "one standard deviation of the initial uncertainty", [&] {
    v.number("position", p.initial.position, C::kPositive, "[m]");
    v.number("yaw", p.initial.yaw, C::kPositive, "[rad]");
    v.number("roll_pitch", p.initial.roll_pitch, C::kPositive, "[rad]");
    v.number("velocity", p.initial.velocity, C::kPositive, "[m/s]");
    v.number("angular_velocity", p.initial.angular_velocity, C::kPositive, "[rad/s]");
    v.number("acceleration", p.initial.acceleration, C::kPositive, "[m/s^2]");
    v.number("gyro_bias", p.initial.gyro_bias, C::kPositive, "[rad/s]");
    v.number("accel_bias", p.initial.accel_bias, C::kPositive, "[m/s^2]");
    v.number("gravity", p.initial.gravity, C::kPositive, "[rad] of direction");
    v.number("extrinsic_rotation", p.initial.extrinsic_rotation, C::kPositive,
             "[rad] roll and pitch");
    v.number("extrinsic_yaw", p.initial.extrinsic_yaw, C::kPositive,
             "[rad] held near the drawing's (unobservable)");
    v.number("extrinsic_translation", p.initial.extrinsic_translation, C::kPositive,
             "[m] held near the drawing's (barely observable)");
  });
  v.count("initial_refine_iterations", p.initial_refine_iterations, 1, 1000,
          "iterations of the first prior-map refinement of the start pose");
  v.number("initial_search_radius", p.initial_search_radius, C::kNonNegative,
           "[m] start pose searched on the prior map within this radius");
  v.number("initial_search_step", p.initial_search_step, C::kPositive, "[m] grid of that search");
  v.number("recovery_gap_s", p.recovery_gap_s, C::kPositive,
           "[s] LiDAR gaps longer than this search again");
  v.number("recovery_radius_per_s", p.recovery_radius_per_s, C::kNonNegative,
           "[m/s] search radius per s of gap");
  v.number("recovery_max_radius", p.recovery_max_radius, C::kNonNegative, "[m]");
  v.number("recovery_step", p.recovery_step, C::kPositive, "[m] grid of the recovery search");
  v.number("prior_sigma", p.prior_sigma, C::kPositive,
           "[m] point-to-plane std against the prior map");
  v.number("local_sigma", p.local_sigma, C::kPositive, "[m] ... against the local map");
  v.number("prior_gate", p.prior_gate, C::kPositive,
           "[m] larger prior-map distances are not associated");
  v.number("local_gate", p.local_gate, C::kPositive, "[m] ... local-map distances");
  v.count("local_neighbours", p.local_neighbours, 3, 64, "k of the local plane fit");
  v.number("local_max_neighbour_distance", p.local_max_neighbour_distance, C::kPositive,
           "[m] farther neighbours make no plane");
  v.section("local_map", "the live local map (voxel hash)", [&] {
    v.number("voxel_size", p.local_map.voxel_size, C::kPositive, "[m] edge of a hashed voxel");
    v.count("max_points_per_voxel", p.local_map.max_points_per_voxel, 1, 100000,
            "a full voxel takes no more");
    v.number("min_point_spacing", p.local_map.min_point_spacing, C::kNonNegative,
             "[m] closer points are dropped");
    v.count("max_voxels", p.local_map.max_voxels, 1, 100000000,
            "capacity; the least recently seen go");
    v.number("max_range", p.local_map.max_range, C::kPositive, "[m] farther voxels go");
    v.number("range_check_travel", p.local_map.range_check_travel, C::kPositive,
             "[m] the range rule runs again after this travel");
    v.count("max_age_frames", p.local_map.max_age_frames, 0, 1000000000,
            "voxels unseen longer go; 0: no limit");
    v.number("max_search_radius", p.local_map.max_search_radius, C::kPositive,
             "[m] nearest() reports no farther");
  });
  v.section("local_plane", "the local-map plane of a sweep point", [&] {
    v.count("min_points", p.local_plane.min_points, 3, 64, "fewer neighbours give no plane");
    v.number("max_point_distance", p.local_plane.max_point_distance, C::kPositive,
             "[m] a neighbour this far from the plane rejects it");
    v.number("min_spread", p.local_plane.min_spread, C::kNonNegative,
             "[m] below it the neighbours are a line");
  });
  v.number("reassociate_translation", p.reassociate_translation, C::kPositive,
           "[m] the iterate moved more: associate again");
  v.number("reassociate_rotation", p.reassociate_rotation, C::kPositive, "[rad]");
  v.number("evidence_cell", p.evidence_cell, C::kPositive, "[m] grid of the map-change evidence");
}

}  // namespace duloc::config
