// The estimator's event loop: IMU measurements, propagation (IMU or CV model), and the per-sweep
// deskew + dual-map iterated update + local-map insertion.
#include "duloc/core/estimator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "duloc/core/pose_search.hpp"

namespace duloc::core {

Estimator::Estimator(const EstimatorParams& params, const PriorMap* prior)
    : params_(params),
      prior_(prior),
      local_map_(params.local_map),
      imu_noise_(params.imu_noise, datasheetSigma(params.imu)),
      head_calibrator_(params.head_calibration, params.heads) {
  params_.validate();
}

void Estimator::setInitialPose(const InitialPose& pose) { initial_pose_ = pose; }

PropagationMode Estimator::modeAt(StampNs stamp) const {
  return imuSilentAt(stamp) ? PropagationMode::kConstantVelocity : PropagationMode::kImu;
}

bool Estimator::imuSilentAt(StampNs stamp) const {
  return !have_imu_ || toSeconds(stamp - last_imu_stamp_) > params_.imu_timeout;
}

void Estimator::propagateTo(StampNs stamp) {
  // eq. (5): without IMU the 100 Hz timer steps the CV model; with IMU one step to the stamp.
  while (stamp > t_) {
    const PropagationMode mode = modeAt(stamp);
    const StampNs step = mode == PropagationMode::kImu
                             ? stamp - t_
                             : std::min(stamp - t_, fromSeconds(params_.cv_step));
    propagate(x_, P_, toSeconds(step), mode, params_.process);
    t_ += step;
    history_.push(t_, x_, mode);
  }
}

void Estimator::processImu(const ImuSample& sample) {
  if (!sample.angular_velocity.allFinite() || !sample.linear_acceleration.allFinite()) {
    ++counters_.imu_non_finite;
    return;
  }
  if (have_imu_ && sample.stamp == last_imu_stamp_) {
    ++counters_.imu_duplicate;
    return;
  }
  const ImuSigma& sigma =
      imu_noise_.update(sample.stamp, sample.angular_velocity, sample.linear_acceleration);
  if (!initialized_) {
    startup_imu_.push_back(sample);
    if (startup_imu_.size() > 400) startup_imu_.erase(startup_imu_.begin());
    last_imu_stamp_ = std::max(last_imu_stamp_, sample.stamp);
    have_imu_ = true;
    return;
  }
  if (sample.stamp < t_) {
    if (toSeconds(t_ - sample.stamp) > params_.late_imu_tolerance) {
      ++counters_.imu_out_of_order;
      return;
    }
    ++counters_.imu_late_used;  // jitter: apply at the filter's time rather than lose it
  } else {
    propagateTo(sample.stamp);
  }
  const ImuUpdateResult result = updateWithImu(x_, P_, sample.angular_velocity,
                                               sample.linear_acceleration, params_.imu, sigma);
  if (result.rejected) {
    ++counters_.imu_gated;
  } else {
    ++counters_.imu_used;
  }
  last_imu_stamp_ = std::max(last_imu_stamp_, sample.stamp);
  have_imu_ = true;
  history_.push(t_, x_, PropagationMode::kImu);
}

SweepReport Estimator::processSweep(const LidarSweep& sweep) {
  if (sweep.frame_id != kFusedLidarFrame) {
    // A head's own sweep (its frame, its clock) read as the fused one would put every point metres
    // off: refuse it loudly rather than diverge.
    throw std::invalid_argument("Estimator: a sweep in frame '" + sweep.frame_id + "' (expected '" +
                                std::string(kFusedLidarFrame) +
                                "': fuse the heads first, core::HeadFusion)");
  }
  PreprocessParams thinning = params_.preprocess;
  thinning.voxel_size = voxel_size_ > 0.0 ? voxel_size_ : params_.preprocess.voxel_size;
  PreprocessedSweep input = preprocessSweep(sweep, thinning);
  head_calibrator_.correct(
      input.points);  // each head's mount as calibrated so far, before deskewing
  voxel_size_ = nextVoxelSize(thinning.voxel_size, input.points.size(), params_.preprocess);
  StampNs end_stamp = sweep.stamp + fromSeconds(input.end_time);
  // IMU samples stamped after the sweep's last point may already be in (same arrival time): then
  // the sweep is deskewed to the filter's time instead. Older sweeps are out of order.
  const bool stale = initialized_ && t_ - end_stamp > fromSeconds(params_.late_sweep_tolerance);
  if (input.points.empty() || !initial_pose_ || stale) {
    ++counters_.sweeps_skipped;
    SweepReport skipped;
    skipped.end_stamp = end_stamp;
    input.points.clear();
    skipped.input = std::move(input);
    return skipped;
  }
  if (!initialized_) return initialize(sweep, std::move(input));

  end_stamp = std::max(end_stamp, t_);
  SweepReport report;
  report.end_stamp = end_stamp;
  report.constant_velocity = imuSilentAt(end_stamp);
  counters_.cv_sweeps += report.constant_velocity ? 1 : 0;
  propagateTo(end_stamp);
  deskewToSweepEnd(input.points, sweep.stamp, end_stamp, history_, params_.T_imu_lidar);
  report.lidar_gap_s = toSeconds(end_stamp - last_sweep_end_);
  report.recovery_search = params_.mode != MatchMode::kLio && prior_ != nullptr &&
                           prior_->planeCount() > 0 && report.lidar_gap_s > params_.recovery_gap_s;
  if (report.recovery_search)
    report.recovery_shift_m = recoverAfterGap(input.points, report.lidar_gap_s);

  // lio mode uses the prior map only to refine the start pose, then runs as odometry.
  const LocalMap* local = params_.mode == MatchMode::kMap ? nullptr : &local_map_;
  const PriorMap* prior = params_.mode == MatchMode::kLio ? nullptr : prior_;
  SweepMatcher matcher(params_, prior, local, input.points, params_.prior_gate);
  matcher.setOccupancy(occupancy_);
  report.update = iteratedUpdate(
      x_, P_, [&matcher](const State& x, std::vector<PlaneMatch>& m) { matcher.associate(x, m); },
      params_.update);
  if (params_.mode == MatchMode::kDual) report.change_evidence = matcher.changeEvidence(x_);
  if (prior != nullptr) head_calibrator_.observe(x_, input.points, *prior, params_.prior_sigma);
  if (local != nullptr) insertIntoLocalMap(input.points, ++frame_);

  history_ = StateHistory();
  history_.push(t_, x_, modeAt(t_));
  return finishSweep(std::move(report), std::move(input));
}

double Estimator::recoverAfterGap(const std::vector<TimedPoint>& points, double gap_s) {
  const double radius =
      std::clamp(params_.recovery_radius_per_s * gap_s, params_.initial_search_radius,
                 std::max(params_.initial_search_radius, params_.recovery_max_radius));
  const PoseSearchResult found = searchPose(*prior_, x_, points, radius, params_.recovery_step);
  // Clearly better only: a pose that is still right scores about as well as its neighbours.
  if (found.score < found.start_score + std::max(10, found.start_score / 5)) return 0.0;
  const double shift = (found.state.p_map_imu - x_.p_map_imu).norm();
  x_ = found.state;
  using I = ErrorIndex;
  const auto atLeast = [this](int index, double sigma) {
    P_(index, index) = std::max(P_(index, index), sigma * sigma);
  };
  atLeast(I::kPosition, params_.recovery_step);  // x and y: the grid's resolution
  atLeast(I::kPosition + 1, params_.recovery_step);
  atLeast(I::kRotation + 2, 0.01);  // yaw: the search's step [rad]
  for (int k = 0; k < 3; ++k)
    atLeast(I::kVelocity + k, 0.5);  // [m/s]: dead reckoning's velocity error
  ++counters_.recoveries;
  return shift;
}

SweepReport Estimator::finishSweep(SweepReport report, PreprocessedSweep input) {
  report.used = true;
  last_sweep_end_ = report.end_stamp;
  report.points_used = input.points.size();
  report.voxel_size = input.voxel_size;
  report.local_map_points = local_map_.size();
  last_sweep_points_ = std::move(input.points);  // the report keeps the counts, not the points
  input.points.clear();
  report.input = std::move(input);
  ++counters_.sweeps_used;
  return report;
}

void Estimator::insertIntoLocalMap(const std::vector<TimedPoint>& points, std::uint64_t frame) {
  std::vector<Eigen::Vector3d> points_map;
  points_map.reserve(points.size());
  for (const TimedPoint& point : points) points_map.push_back(pointInMap(x_, point.p_lidar));
  local_map_.insert(points_map, x_.p_map_imu, frame);
}

std::optional<Eigen::Isometry3d> Estimator::poseAt(StampNs stamp) const {
  if (!initialized_) return std::nullopt;
  const State x = stamp > t_ ? predictState(x_, toSeconds(stamp - t_), modeAt(stamp)) : x_;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = x.R_map_imu;
  T.translation() = x.p_map_imu;
  return T;
}

}  // namespace duloc::core
