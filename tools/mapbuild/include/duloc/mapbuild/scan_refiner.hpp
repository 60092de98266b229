// Optional scan-to-map refinement of the reference poses: each motion-compensated sweep is
// aligned point-to-plane to a map of local planes built from every sweep of the survey, with
// the INS error as a prior, and the rigid correction is applied to the whole sweep.
//
// Why a map of all sweeps at their INS poses, not of the sweeps aligned so far: aligning to
// earlier, already corrected sweeps is LiDAR odometry and drifts (7.9 cm rms after 120 s on a
// yard survey, from 2.3 cm of INS error). The INS error is zero-mean, so planes averaged over
// the many sweeps that see a place carry a fraction of it, and a sweep aligned to them loses
// most of its own error without drifting. Each plane keeps running moments, not points.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "duloc/common/angles.hpp"
#include "duloc/core/voxel_key.hpp"
#include "duloc/mapbuild/deskew.hpp"
#include "duloc/mapbuild/plane_moments.hpp"

namespace duloc::mapbuild {

struct RefineParams {
  double map_voxel_m = 1.0;             ///< edge of the voxels that hold one local plane each [m]
  int min_points_for_plane = 10;        ///< [points]
  double max_plane_thickness_m = 0.04;  ///< rms point-to-plane distance of a usable plane [m]
  double max_residual_m = 0.3;     ///< correspondences farther from their plane are ignored [m]
  double residual_sigma_m = 0.03;  ///< point-to-plane measurement noise [m]
  double huber_m = 0.05;           ///< Huber kernel width [m]
  int point_stride = 8;            ///< match and map every n-th point of a sweep [points]
  int max_iterations = 10;
  int min_correspondences = 100;                     ///< fewer: keep the INS pose [points]
  double prior_position_sigma_m = 0.015;             ///< INS position prior [m]
  double prior_angle_sigma_rad = 0.05 * kRadPerDeg;  ///< INS attitude prior [rad]
  double convergence_m = 1e-4;  ///< stop once an update moves a point 10 m away less [m]

  /// Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
};

struct RefineResult {
  Eigen::Isometry3d T_correction = Eigen::Isometry3d::Identity();  ///< applied in `map`: p <- T p
  std::size_t correspondences = 0;
  int iterations = 0;
};

class ScanRefiner {
 public:
  explicit ScanRefiner(const RefineParams& params = {});

  /// Pass 1: adds every point_stride-th point of a sweep (deskewed with the INS poses).
  void addToMap(const DeskewedSweep& sweep);
  /// Pass 2: the correction of one sweep (deskewed with the INS poses); the identity if fewer
  /// than min_correspondences points match a plane. The first call fits the planes.
  RefineResult align(const DeskewedSweep& sweep);

 private:
  struct Voxel {
    PlaneMoments moments;  ///< relative to the voxel's low corner
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    bool planar = false;
  };
  const Voxel* planeAt(const Eigen::Vector3d& p_map) const;
  void fitPlane(const core::VoxelKey& key, Voxel& voxel) const;
  void fitPlanes();

  RefineParams params_;
  bool fitted_ = false;
  std::unordered_map<core::VoxelKey, Voxel, core::VoxelKeyHash> voxels_;
};

}  // namespace duloc::mapbuild
