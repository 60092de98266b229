// Builders of healthy reports and alerts and a manual clock for the monitor's unit tests.
#pragma once

#include <fmt/format.h>

#include <string>

#include "duloc/monitor/alert.hpp"
#include "duloc/monitor/reports.hpp"

namespace duloc::monitor::testing {

/// The monitor clock of a test: starts at 1000 s, advanced by hand.
struct ManualClock {
  StampNs now_ns = 1000 * kNsPerSecond;
  StampNs advance(double seconds) { return now_ns += fromSeconds(seconds); }
};

/// A tracking vehicle at (x, y) heading east at `speed_mps`.
inline PoseReport healthyPose(const std::string& id, StampNs stamp_ns, double x, double y,
                              double speed_mps = 0.0) {
  PoseReport pose;
  pose.vehicle_id = id;
  pose.writer = 1;
  pose.stamp_ns = stamp_ns;
  pose.p_map_imu = {x, y, 0.0};
  pose.v_map = {speed_mps, 0.0, 0.0};
  pose.state = static_cast<int>(VehicleState::kTracking);
  return pose;
}

/// A tracking vehicle's health with nominal rates and a clean map check.
inline HealthReport healthyHealth(const std::string& id, StampNs stamp_ns) {
  HealthReport h;
  h.vehicle_id = id;
  h.writer = 1;
  h.stamp_ns = stamp_ns;
  h.state = static_cast<int>(VehicleState::kTracking);
  h.prior_inlier_ratio = 0.8;
  h.prior_residual_rms_m = 0.05;
  h.position_sigma_m = 0.05;
  h.map_check_offset_m = 0.03;
  h.map_check_yaw_rad = 0.002;
  h.map_check_inlier_ratio = 0.7;
  h.imu_rate_hz = 100.0;
  h.lidar_rate_hz = 10.0;
  return h;
}

/// An active alert of a vehicle, raised at `raised_ns`.
inline Alert activeAlert(AlertKind kind, const std::string& vehicle_id, StampNs raised_ns,
                         std::string message = "raised") {
  Alert a;
  a.kind = kind;
  a.vehicle_id = vehicle_id;
  a.alert_id = alertId(kind, vehicle_id);
  a.active = true;
  a.raised_ns = raised_ns;
  a.value = 1.5;
  a.message = std::move(message);
  return a;
}

/// A square tile of `size_m` at grid cell (ix, iy).
inline MapTile tileAt(int ix, int iy, double size_m = 50.0, std::uint64_t version = 1) {
  MapTile tile;
  tile.name = fmt::format("t_{:+05d}_{:+05d}", ix, iy);
  tile.ix = ix;
  tile.iy = iy;
  tile.min_x_m = ix * size_m;
  tile.min_y_m = iy * size_m;
  tile.max_x_m = (ix + 1) * size_m;
  tile.max_y_m = (iy + 1) * size_m;
  tile.version = version;
  return tile;
}

}  // namespace duloc::monitor::testing
