// Pose, odometry and health publication of one vehicle (see vehicle_reporter.hpp).
#include "duloc/agent_fleet/vehicle_reporter.hpp"

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "duloc/fleet/pose_conversions.hpp"

namespace duloc::agent_fleet {

namespace {

/// [s] the last sweep's signals still describe the filter (5 sweeps at 10 Hz).
constexpr double kSweepSignalsValidS = 0.5;

/// The 6x6 (position, rotation) block of the filter covariance, in the wire order.
Eigen::Matrix<double, 6, 6> poseCovariance(const core::ErrorMatrix& P) {
  constexpr int kP = core::ErrorIndex::kPosition;
  constexpr int kR = core::ErrorIndex::kRotation;
  Eigen::Matrix<double, 6, 6> C;
  C.topLeftCorner<3, 3>() = P.block<3, 3>(kP, kP);
  C.topRightCorner<3, 3>() = P.block<3, 3>(kP, kR);
  C.bottomLeftCorner<3, 3>() = P.block<3, 3>(kR, kP);
  C.bottomRightCorner<3, 3>() = P.block<3, 3>(kR, kR);
  return C;
}

double positionSigma(const core::ErrorMatrix& P) {
  constexpr int kP = core::ErrorIndex::kPosition;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(P.block<3, 3>(kP, kP));
  return std::sqrt(std::max(0.0, eig.eigenvalues()(2)));
}

Eigen::Isometry3d imuLidar(const core::State& x) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = x.R_imu_lidar;
  T.translation() = x.p_imu_lidar;
  return T;
}

/// The evidence grid is the estimator's, whatever the reporter's params say.
HealthAccumulatorParams accumulatorParams(const ReporterParams& params, const core::Estimator& estimator) {
  HealthAccumulatorParams p = params.accumulator;
  p.evidence_cell_m = estimator.params().evidence_cell;
  return p;
}

}  // namespace

VehicleReporter::VehicleReporter(const ReporterParams& params, const core::Estimator& estimator,
                                 const core::PriorMap* prior, ReporterSink sink)
    : params_(params),
      estimator_(estimator),
      prior_(prior),
      sink_(std::move(sink)),
      accumulator_(params.vehicle_id, modeMsg(), accumulatorParams(params, estimator)),
      classifier_(params.health) {
  core::validate(params_.map_check);
  if (!(params_.map_check_period_s >= 0.0) || !std::isfinite(params_.map_check_period_s)) {
    throw std::invalid_argument("ReporterParams.map_check_period_s must be finite and >= 0 [s]");
  }
}

msg::LocalizationMode VehicleReporter::modeMsg() const {
  switch (params_.mode) {
    case core::MatchMode::kLio:
      return msg::MODE_LIO;
    case core::MatchMode::kMap:
      return msg::MODE_MAP;
    case core::MatchMode::kDual:
      break;
  }
  return msg::MODE_DUAL;
}

bool VehicleReporter::silenced(StampNs now) {
  if (first_stamp_ < 0) first_stamp_ = now;
  return params_.silent_after_s >= 0.0 && toSeconds(now - first_stamp_) > params_.silent_after_s;
}

void VehicleReporter::onImu(StampNs arrival) {
  if (first_arrival_ < 0) first_arrival_ = arrival;
  accumulator_.onImu(arrival);
  tick(arrival);
}

void VehicleReporter::onLidar(StampNs arrival) {
  if (first_arrival_ < 0) first_arrival_ = arrival;
  accumulator_.onLidar(arrival);
  tick(arrival);
}

void VehicleReporter::onSweep(const core::SweepReport& report, double frame_ms, double latency_ms) {
  if (!report.used) return;
  SweepHealth health;
  health.frame_ms = frame_ms;
  health.latency_ms = latency_ms;
  const core::ErrorMatrix& P = estimator_.covariance();
  health.position_sigma_m = positionSigma(P);
  health.yaw_sigma_rad =
      std::sqrt(std::max(0.0, P(core::ErrorIndex::kRotation + 2, core::ErrorIndex::kRotation + 2)));
  if (prior_ != nullptr && prior_->planeCount() > 0 && report.end_stamp >= next_map_check_) {
    next_map_check_ = report.end_stamp + fromSeconds(params_.map_check_period_s);
    const core::State& x = estimator_.state();
    Eigen::Isometry3d T_map_imu = Eigen::Isometry3d::Identity();
    T_map_imu.linear() = x.R_map_imu;
    T_map_imu.translation() = x.p_map_imu;
    const auto start = std::chrono::steady_clock::now();
    last_map_check_ = core::checkAgainstPriorMap(estimator_.lastSweepPoints(), T_map_imu, imuLidar(x), *prior_,
                                                 params_.map_check);
    map_check_ms_.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    ++counters_.map_checks;
  }
  health.map_check = last_map_check_;
  accumulator_.onSweep(report, health);
  last_report_ = report;
  last_report_.change_evidence.clear();
  last_sweep_end_ = report.end_stamp;
  have_sweep_ = true;
  classifier_.update(healthInput(report.end_stamp));
}

core::HealthInput VehicleReporter::healthInput(StampNs now) const {
  core::HealthInput in;
  in.stamp = now;
  in.tracking = estimator_.tracking();
  in.imu_silent = in.tracking && estimator_.imuSilentAt(now);
  in.mode = params_.mode;
  in.seconds_since_sweep = have_sweep_ ? toSeconds(now - last_sweep_end_) : 0.0;
  in.have_sweep = have_sweep_ && in.seconds_since_sweep < kSweepSignalsValidS;
  const int source = params_.mode == core::MatchMode::kLio ? 1 : 0;
  in.matches = last_report_.update.matches[source];
  in.inliers = last_report_.update.inliers[source];
  in.residual_rms_m = last_report_.update.residual_rms[source];
  in.position_information = last_report_.update.min_position_information;
  in.position_sigma_m = positionSigma(estimator_.covariance());
  // Rates count over a window: judged once a whole window of sensor time has passed.
  const bool warm =
      first_arrival_ >= 0 && toSeconds(now - first_arrival_) >= params_.accumulator.rate_window_s;
  if (warm) {
    in.lidar_rate_hz = accumulator_.lidarRateHz(now);
    in.imu_rate_hz =
        in.imu_silent ? in.imu_rate_hz : accumulator_.imuRateHz(now);  // silence is CV_FALLBACK
  }
  const core::MapCheckResult& check = accumulator_.lastMapCheck();
  in.map_check_valid = check.valid;
  in.map_offset_m = check.offset_m;
  in.map_yaw_rad = check.yaw_rad;
  in.map_inlier_ratio = check.inlier_ratio;
  return in;
}

void VehicleReporter::onPose(const StampedPose& pose, bool constant_velocity) {
  accumulator_.onPose(pose.stamp, pose.position, constant_velocity);
  if (poses_seen_++ % static_cast<std::uint64_t>(params_.pose_decimation) != 0) return;
  if (silenced(pose.stamp)) {
    ++counters_.suppressed;
    return;
  }
  fleet::PoseEstimate estimate;
  estimate.vehicle_id = params_.vehicle_id;
  estimate.stamp = pose.stamp;
  estimate.seq = ++pose_seq_;
  estimate.T_map_imu = pose.transform();
  const core::State& x = estimator_.state();
  estimate.v_map = x.v_map;
  estimate.w_imu = x.w_imu;
  estimate.covariance = poseCovariance(estimator_.covariance());
  estimate.mode = modeMsg();
  estimate.state = toMsg(classifier_.verdict().state);
  msg::VehiclePose sample = fleet::toVehiclePose(estimate);
  nav_msgs::msg::Odometry odometry = fleet::toOdometry(estimate);
  if (sink_.pose) sink_.pose(sample);
  if (sink_.odometry) sink_.odometry(odometry);
  ++counters_.poses_published;
}

void VehicleReporter::tick(StampNs now) {
  if (next_health_ == 0) next_health_ = now + fromSeconds(params_.health_period_s);
  if (now < next_health_) return;
  next_health_ += fromSeconds(params_.health_period_s);
  if (next_health_ <= now) next_health_ = now + fromSeconds(params_.health_period_s);
  // Between sweeps the facts (no sweep for long, IMU silent) still count.
  const core::HealthVerdict verdict = classifier_.update(healthInput(now));
  msg::VehicleHealth health = accumulator_.report(now, verdict);
  if (silenced(now)) {
    ++counters_.suppressed;
    return;
  }
  if (sink_.health) sink_.health(health);
  ++counters_.health_published;
}

}  // namespace duloc::agent_fleet
