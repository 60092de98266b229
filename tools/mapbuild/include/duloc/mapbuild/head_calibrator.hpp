// Self-calibration of the survey vehicle's LiDAR head mounts from the survey itself: the
// correction of each head's mount (relative to the IMU, whose attitude the INS gives) that makes
// the map agree with itself. Gauss-Newton on the plane adjustment (plane_adjustment.hpp) with a
// weak prior of the build tolerance, the planes re-fitted at every iteration; directions the
// survey does not observe (too little information against the prior, e.g. a common height of
// all heads, which only moves the whole map) are left at the nominal mount.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "duloc/common/angles.hpp"
#include "duloc/mapbuild/calibration_samples.hpp"
#include "duloc/mapbuild/mount_correction.hpp"
#include "duloc/mapbuild/plane_adjustment.hpp"

namespace duloc::mapbuild {

struct HeadCalibrationParams {
  PlaneAdjustmentParams planes;
  /// Prior of each head's mount relative to the IMU, 1 sigma per axis: the build tolerance of a
  /// head (0.15 deg, 1.5 cm) and of the IMU (0.3 deg, 2 cm) together, rounded up.
  double prior_rotation_sigma_rad = 0.4 * kRadPerDeg;  ///< [rad]
  double prior_translation_sigma_m = 0.03;             ///< [m]
  bool estimate_translation = true;  ///< false: rotations only, translations stay nominal
  /// A direction (of the prior-whitened information) is observed when the survey's information
  /// is at least this many times the prior's [-].
  double min_information_ratio = 25.0;
  int max_iterations = 10;
  /// The Cauchy width of the first iteration, halved at every iteration down to planes.cauchy_m:
  /// the uncalibrated map's disagreements (the signal) are far wider than the final noise, and a
  /// narrow kernel from the start would weigh them down and creep towards the solution [m].
  double initial_cauchy_m = 0.2;
  /// Iterations of each jackknife solve; it starts from the full survey's solution [-].
  int jackknife_iterations = 4;
  double converged_rotation_rad = 5e-5;   ///< stop once no rotation moves more (0.003 deg) [rad]
  double converged_translation_m = 3e-4;  ///< and no translation [m]
  /// The sigmas: the spread of the estimates that leave out one of this many contiguous blocks of
  /// the survey (delete-one jackknife), which sees the INS's slow errors that the formal
  /// covariance of a million correlated points does not; 0: the formal sigmas only [-].
  int jackknife_blocks = 8;

  /// Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
};

struct HeadMountEstimate {
  MountCorrection correction;
  Eigen::Vector3d rotation_sigma_rad = Eigen::Vector3d::Zero();   ///< [rad]
  Eigen::Vector3d translation_sigma_m = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d formal_rotation_sigma_rad =
      Eigen::Vector3d::Zero();  ///< from the information matrix [rad]
  Eigen::Vector3d formal_translation_sigma_m = Eigen::Vector3d::Zero();  ///< [m]
};

struct CalibrationIteration {
  double rms_residual_m = 0.0;  ///< before the step
  std::size_t planes = 0;
  std::size_t points = 0;
  double max_step_rotation_rad = 0.0;
  double max_step_translation_m = 0.0;
  std::vector<MountCorrection> corrections;  ///< after the step, per head
};

struct HeadCalibrationResult {
  std::vector<HeadMountEstimate> heads;
  std::vector<CalibrationIteration> history;
  int iterations = 0;
  bool converged = false;
  std::size_t estimated_dofs = 0;  ///< 6 or 3 per head
  std::size_t observed_dofs = 0;   ///< of those, observed (the rest stays nominal)
  /// The unobserved directions (columns, over the estimated dofs in the order head 0 rotation,
  /// [translation], head 1 ...), unit length.
  Eigen::MatrixXd unobserved;
  /// Per whitened direction, the survey's information over the prior's, ascending [-].
  Eigen::VectorXd information_ratios;
};

class HeadCalibrator {
 public:
  explicit HeadCalibrator(const HeadCalibrationParams& params = {});
  /// The heads' corrections from `samples` (fused with the nominal mounts).
  HeadCalibrationResult calibrate(const CalibrationSamples& samples) const;

 private:
  struct Solution {
    std::vector<MountCorrection> corrections;
    Eigen::MatrixXd covariance;  ///< over the estimated dofs
    HeadCalibrationResult summary;
  };
  Solution solve(const CalibrationSamples& samples, std::vector<MountCorrection> start,
                 SweepRange left_out, int max_iterations) const;

  HeadCalibrationParams params_;
};

}  // namespace duloc::mapbuild
