// Online calibration of each LiDAR head's mount against the prior map. The fused sweep puts every
// head's points into `base` with the nominal T_base_head of vehicle.yaml; a real head sits a few
// tenths of a degree and a centimetre or two off it (a bracket's build tolerance), and 0.3 deg at
// 30 m is 16 cm. Two heads off in different ways make one sweep that fits no map: the filter's
// pose settles on a compromise, mostly wrong in height. One shared LiDAR-IMU extrinsic cannot take
// it up; a correction per head can.
//
// Per head h, the correction is a small rotation phi_h and translation rho_h in the head's own
// frame, T_base_head_true ~= T_base_head * (Exp(phi_h), rho_h). Every few sweeps, with the filter's
// pose held, each head's points are matched to the prior map's planes and give a linear least
// squares problem in (phi_h, rho_h); the problems are accumulated with forgetting (a recursive
// information filter) on top of a prior of the build tolerance. What a stretch of scenery cannot
// observe (an open quay shows only the ground) keeps what earlier scenery or the prior said:
// the information, not a threshold, decides. Common motions of both heads are taken up by the
// filter's pose, so the calibrator sees the heads' disagreement, which is what distorts the sweep.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "duloc/core/prior_map.hpp"
#include "duloc/core/state.hpp"
#include "duloc/core/sweep_preprocessing.hpp"

namespace duloc::core {

/// One head of the fused sweep: which rings are its, and its nominal mount.
struct HeadMount {
  std::uint16_t first_ring = 0;  ///< its rings in the fused sweep start here
  std::uint16_t rings = 16;      ///< [count]
  Eigen::Isometry3d T_base_head = Eigen::Isometry3d::Identity();
};

struct HeadCalibrationParams {
  bool enabled = true;              ///< false: the nominal mounts are used as they are
  int period_sweeps = 5;            ///< a calibration step every n-th sweep (2 Hz at 10 Hz)
  double forgetting = 0.995;        ///< weight of the past per step (memory ~100 s at 2 Hz)
  double prior_rotation = 0.005;    ///< [rad] 1 sigma per axis of the mount's build tolerance
  double prior_translation = 0.03;  ///< [m] 1 sigma per axis (when estimate_translation)
  /// Estimate the heads' translations too. Off by default: a translation common to the heads is
  /// the pose's (unobservable against it), and what is left, a centimetre between two heads 15 m
  /// apart, distorts a sweep far less than their tilts; estimated, the common part wanders and
  /// takes the reported IMU position with it.
  bool estimate_translation = false;
  double gate = 0.3;    ///< [m] points farther from their prior-map plane are not used
  int min_points = 50;  ///< per head and step; fewer: the head's step is skipped
  /// [rad], [m]: a correction beyond these is not a calibration error (a head knocked loose, a
  /// wrong map): it is not applied, and the last accepted correction is kept.
  double max_rotation = 0.035;
  double max_translation = 0.15;
};

/// Throws std::invalid_argument naming the first bad field.
void validate(const HeadCalibrationParams& params);

/// The current estimate of one head.
struct HeadCorrection {
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();     ///< [rad] phi_h, head frame
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< [m] rho_h, head frame
  /// 1 sigma of (phi, rho) from the accumulated information and the prior [rad, m]
  Eigen::Matrix<double, 6, 1> sigma = Eigen::Matrix<double, 6, 1>::Zero();
  int points = 0;    ///< used in the last step
  int steps = 0;     ///< steps that used this head
  int rejected = 0;  ///< solutions beyond max_rotation / max_translation
};

class HeadCalibrator {
 public:
  HeadCalibrator(const HeadCalibrationParams& params, std::vector<HeadMount> heads);

  /// Enabled, with at least two heads (one head's mount error is the LiDAR-IMU extrinsic's).
  bool active() const { return params_.enabled && heads_.size() >= 2; }
  /// The head whose rings hold `ring`, or -1.
  int headOf(std::uint16_t ring) const;

  /// The current corrections applied to a sweep's points (in `base`, before deskewing).
  void correct(std::vector<TimedPoint>& points) const;
  /// Counts a sweep; on every period_sweeps-th, one step with the (corrected, deskewed) points at
  /// the updated state x. point_sigma [m]: the prior map's point-to-plane std.
  void observe(const State& x, const std::vector<TimedPoint>& points, const PriorMap& prior,
               double point_sigma);

  const std::vector<HeadCorrection>& corrections() const { return estimates_; }
  /// d(point in base)/d(phi_h, rho_h) at a point p_base of head h under its current correction.
  Eigen::Matrix<double, 3, 6> pointJacobian(int head, const Eigen::Vector3d& p_base) const;
  /// Head h's correction as a transform of base points: T_base_head (Exp(phi), rho) T_base_head^-1.
  Eigen::Isometry3d baseCorrection(int head) const;

 private:
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  void step(const State& x, const std::vector<TimedPoint>& points, const PriorMap& prior,
            double point_sigma);
  void solve(std::size_t head);

  HeadCalibrationParams params_;
  std::vector<HeadMount> heads_;
  std::vector<HeadCorrection> estimates_;
  std::vector<Matrix6> information_;  ///< accumulated J^T W J per head (without the prior)
  std::vector<Vector6> gradient_;     ///< accumulated J^T W (r - J delta) per head
  std::vector<Eigen::Isometry3d> base_corrections_;
  int sweeps_ = 0;
};

}  // namespace duloc::core
