// The 1 Hz health report from per-sweep events (see health_accumulator.hpp).
#include "duloc/agent/health_accumulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "duloc/common/statistics.hpp"
#include "duloc/map_tiles/tile_id.hpp"
#include "duloc/wire/fleet_enums.hpp"

namespace duloc::agent {

namespace {

double ratio(int part, int whole) {
  return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

}  // namespace

HealthAccumulator::HealthAccumulator(std::string vehicle_id, msg::LocalizationMode mode,
                                     const HealthAccumulatorParams& params)
    : vehicle_id_(std::move(vehicle_id)), mode_(mode), params_(params) {}

void HealthAccumulator::onSweep(const core::SweepReport& report, const SweepHealth& health) {
  if (!report.used) return;
  last_ = health;
  Interval& in = interval_;
  const core::UpdateReport& u = report.update;
  const double eig = u.min_position_information;
  in.min_eig = in.sweeps == 0 ? eig : std::min(in.min_eig, eig);
  ++in.sweeps;
  in.prior_matches += u.matches[0];
  in.local_matches += u.matches[1];
  in.prior_inlier_ratio += ratio(u.inliers[0], u.matches[0]);
  in.local_inlier_ratio += ratio(u.inliers[1], u.matches[1]);
  in.prior_rms += u.residual_rms[0];
  in.local_rms += u.residual_rms[1];
  in.iterations += u.iterations;
  in.position_sigma += health.position_sigma_m;
  in.yaw_sigma += health.yaw_sigma_rad;
  in.frame_ms.push_back(health.frame_ms);
  in.latency_ms.push_back(health.latency_ms);
  for (const auto& [cell, evidence] : report.change_evidence) {
    core::ChangeEvidence& sum = in.evidence[cell];
    sum.local_matched += evidence.local_matched;
    sum.prior_unexplained += evidence.prior_unexplained;
    sum.prior_unoccupied += evidence.prior_unoccupied;
  }
}

void HealthAccumulator::onPose(StampNs /*stamp*/, const Eigen::Vector3d& p_map_imu,
                               bool constant_velocity) {
  cv_poses_ += constant_velocity ? 1 : 0;
  if (poses_seen_ >= 2) {
    // Constant-velocity prediction from the two previous poses (same period).
    const Eigen::Vector3d predicted = 2.0 * p_prev_ - p_prev2_;
    interval_.max_jump = std::max(interval_.max_jump, (p_map_imu - predicted).norm());
  }
  p_prev2_ = p_prev_;
  p_prev_ = p_map_imu;
  poses_seen_ = std::min(poses_seen_ + 1, 2);
}

msg::VehicleHealth HealthAccumulator::report(StampNs now, const core::HealthVerdict& verdict,
                                             const core::SensorRates& rates) {
  msg::VehicleHealth h;
  h.vehicle_id(vehicle_id_);
  h.stamp_ns(now);
  h.seq(++seq_);
  h.state(wire::toMsg(verdict.state));
  h.mode(mode_);
  h.reason(verdict.reason);
  const Interval& in = interval_;
  const double n = std::max<double>(1.0, in.sweeps);
  h.sweeps(in.sweeps);
  h.prior_matches(in.prior_matches / n);
  h.local_matches(in.local_matches / n);
  h.prior_inlier_ratio(in.prior_inlier_ratio / n);
  h.local_inlier_ratio(in.local_inlier_ratio / n);
  h.prior_residual_rms_m(in.prior_rms / n);
  h.local_residual_rms_m(in.local_rms / n);
  h.iterations(in.iterations / n);
  h.degeneracy_min_eig(in.min_eig);
  h.position_sigma_m(in.position_sigma / n);
  h.yaw_sigma_rad(in.yaw_sigma / n);
  const core::MapCheckResult& check = last_.map_check;
  h.map_check_offset_m(check.valid ? check.offset_m : 0.0);
  h.map_check_yaw_rad(check.valid ? check.yaw_rad : 0.0);
  h.map_check_inlier_ratio(check.valid ? check.inlier_ratio : 0.0);
  h.max_pose_jump_m(in.max_jump);
  h.imu_rate_hz(rates.imu_hz);
  h.lidar_rate_hz(rates.lidar_hz);
  h.frame_ms_median(median(in.frame_ms));
  h.frame_ms_max(in.frame_ms.empty() ? 0.0
                                     : *std::max_element(in.frame_ms.begin(), in.frame_ms.end()));
  h.latency_ms(median(in.latency_ms));
  h.cv_poses(cv_poses_);
  h.bad_input(bad_input_);
  h.manifest_version(tiles_.manifest_version);
  h.tiles_in_use(tiles_.tiles);
  h.change_evidence(tileEvidence(in.evidence, params_.evidence_cell_m, tiles_.tile_size_m));
  interval_ = Interval{};
  return h;
}

std::vector<msg::TileChangeEvidence> tileEvidence(
    const std::map<std::pair<std::int32_t, std::int32_t>, core::ChangeEvidence>& cells,
    double cell_m, double tile_size_m) {
  std::map<std::string, msg::TileChangeEvidence> by_tile;
  const auto per_edge = static_cast<long>(std::lround(tile_size_m / cell_m));
  for (const auto& [cell, evidence] : cells) {
    if (evidence.local_matched <= 0) continue;
    const double x = (cell.first + 0.5) * cell_m;
    const double y = (cell.second + 0.5) * cell_m;
    const map_tiles::TileId id = map_tiles::tileIdAt(x, y, tile_size_m);
    const std::string name = map_tiles::tileName(id);
    const auto points = static_cast<std::uint32_t>(evidence.local_matched);
    const auto unexplained = static_cast<std::uint32_t>(std::max(0, evidence.prior_unoccupied));
    msg::TileChangeEvidence& tile = by_tile[name];
    tile.tile_id(name);
    tile.cell_m(cell_m);
    tile.points(tile.points() + points);
    tile.unexplained(tile.unexplained() + unexplained);
    msg::CellChangeEvidence sub;
    const auto local = [per_edge](double v, double origin, double edge) {
      return static_cast<std::uint16_t>(
          std::clamp<long>(static_cast<long>(std::floor((v - origin) / edge)), 0, per_edge - 1));
    };
    sub.ix(local(x, id.ix * tile_size_m, cell_m));
    sub.iy(local(y, id.iy * tile_size_m, cell_m));
    sub.points(points);
    sub.unexplained(unexplained);
    tile.cells().push_back(sub);  // cells come in (x, y) order: sorted within the tile too
  }
  std::vector<msg::TileChangeEvidence> out;
  out.reserve(by_tile.size());
  for (auto& [name, tile] : by_tile) out.push_back(std::move(tile));
  return out;
}

}  // namespace duloc::agent
