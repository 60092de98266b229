// The map's self-consistency as normal equations in the heads' mount corrections: the samples,
// put into `map` with the current corrections, fill voxels; each voxel that holds a plane seen by
// more than one sweep gives every point a point-to-plane residual; the plane's own parameters
// (offset and tilt) are eliminated per voxel (Schur complement), so what is left is how much the
// sweeps disagree about the plane, never where the plane is. This is the plane adjustment of
// BALM (Liu and Zhang, "BALM: Bundle Adjustment for Lidar Mapping", RA-L 2021: the cost is the
// sum over voxels of the points' variance across their plane, eq. (4)) linearised at fixed
// normals, with the mounts in place of the poses: the INS poses are held.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "duloc/mapbuild/calibration_samples.hpp"
#include "duloc/mapbuild/mount_correction.hpp"

namespace duloc::mapbuild {

struct PlaneAdjustmentParams {
  double voxel_m = 1.0;           ///< edge of the voxels that hold one local plane each [m]
  int min_points_per_plane = 10;  ///< [points]
  /// rms distance to its plane of a usable voxel [m]; loose, because the uncalibrated map is warped
  /// (a head tilted 0.3 deg puts a point 16 cm off at 30 m).
  double max_plane_thickness_m = 0.15;
  double min_planarity = 16.0;     ///< the second eigenvalue over the smallest, at least [-]
  double residual_sigma_m = 0.03;  ///< point-to-plane noise of one point [m]
  double cauchy_m = 0.05;          ///< Cauchy kernel width (traffic, edges, clutter) [m]
  double max_residual_m = 0.5;     ///< farther points are left out [m]

  /// Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
};

/// 0.5 x^T H x + g^T x approximates the change of the robust cost for corrections moved by x
/// (MountCorrection::plus per head, 6 values per head: rotation then translation), planes
/// eliminated.
struct NormalEquations {
  Eigen::MatrixXd H;  ///< (6 heads) x (6 heads) [1/rad^2, 1/(rad m), 1/m^2]
  Eigen::VectorXd g;
  double cost = 0.0;            ///< 0.5 sum of rho(r) / sigma^2 before the step
  std::size_t planes = 0;       ///< voxels used
  std::size_t points = 0;       ///< samples used
  double rms_residual_m = 0.0;  ///< weighted rms point-to-plane distance
};

/// Sweeps [begin, end) of the samples (the jackknife leaves one block of the survey out).
struct SweepRange {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  bool contains(std::uint32_t sweep) const { return sweep >= begin && sweep < end; }
};

/// The normal equations at `corrections` (one per head of the samples), without the samples of
/// the sweeps in `left_out`.
NormalEquations linearizePlaneAdjustment(const CalibrationSamples& samples,
                                         const std::vector<MountCorrection>& corrections,
                                         const PlaneAdjustmentParams& params,
                                         SweepRange left_out = {});

}  // namespace duloc::mapbuild
