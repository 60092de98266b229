// The Velodyne VLP-16 beam model: laser elevations, firing order and timing, azimuth over time,
// and where each head sits on the vehicle. Pure functions, so tests can check the geometry.
#pragma once

#include <Eigen/Geometry>

#include "duloc/sim/vehicle_rig.hpp"

namespace duloc::sim::vlp16 {

inline constexpr int kLasers = 16;
inline constexpr double kLaserPeriod = 2.304e-6;   ///< [s] between two lasers of one firing
inline constexpr double kFiringCycle = 55.296e-6;  ///< [s] 16 firings and the recharge

/// Elevation of laser `laser_id` (firing order 0..15): -15, +1, -13, +3, ... +15 deg [rad].
double elevation(int laser_id);
/// Ring of a laser, 0..15 from the lowest beam to the highest.
int ringOf(int laser_id);
/// [s] of laser `laser_id` after the start of its firing cycle.
inline double laserOffset(int laser_id) { return laser_id * kLaserPeriod; }
/// Firing cycles in one sweep of 1/rate_hz s whose every laser fires before the sweep ends
/// (1808 at 10 Hz).
int firingsPerSweep(double rate_hz);
/// Azimuth [rad] at `t_s` after the sweep start, clockwise seen from above (the Velodyne sense),
/// zero along the head's x axis at the sweep start.
double azimuthAt(double t_s, double rate_hz);
/// Unit beam direction in the head frame (x forward, y left, z up) for a clockwise azimuth.
Eigen::Vector3d directionInHead(double elevation_rad, double azimuth_rad);

/// Pose of head `head` (0: front left, 1: rear right) in the `lidar` (body) frame.
Eigen::Isometry3d T_lidar_head(const VehicleRig& rig, int head);
/// Unit direction in the `lidar` frame of laser `laser_id` of `head` in firing cycle `firing`.
Eigen::Vector3d beamDirectionInLidar(const VehicleRig& rig, int head, int laser_id, int firing,
                                     double rate_hz);
/// [s] after the sweep start at which laser `laser_id` fires in firing cycle `firing`.
inline double fireTime(int laser_id, int firing) {
  return firing * kFiringCycle + laserOffset(laser_id);
}

}  // namespace duloc::sim::vlp16
