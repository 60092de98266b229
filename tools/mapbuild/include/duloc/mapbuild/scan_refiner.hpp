// Optional scan-to-map refinement of the reference poses: each motion-compensated sweep is
// aligned point-to-plane to the map accumulated from the sweeps before it, with the INS error
// as a prior, and the rigid correction is applied to the whole sweep.
#pragma once

#include <Eigen/Geometry>

#include <cstddef>
#include <unordered_map>
#include <vector>

#include "duloc/mapbuild/deskew.hpp"
#include "duloc/mapbuild/ins_noise.hpp"
#include "duloc/mapbuild/voxel_key.hpp"

namespace duloc::mapbuild {

struct RefineParams {
  double map_voxel_m = 1.0;                       ///< edge of the voxels that hold one local plane each [m]
  int max_points_per_voxel = 20;                  ///< [points]
  int min_points_for_plane = 6;                   ///< [points]
  double max_plane_thickness_m = 0.04;            ///< rms point-to-plane distance of a usable plane [m]
  double max_residual_m = 0.3;                    ///< correspondences farther from their plane are ignored [m]
  double residual_sigma_m = 0.03;                 ///< point-to-plane measurement noise [m]
  double huber_m = 0.05;                          ///< Huber kernel width [m]
  int point_stride = 8;                           ///< match and map every n-th point of a sweep [points]
  int max_iterations = 10;
  int min_correspondences = 100;                  ///< fewer: keep the INS pose [points]
  double prior_position_sigma_m = 0.015;          ///< INS position prior [m]
  double prior_angle_sigma_rad = 0.05 * kRadPerDeg;  ///< INS attitude prior [rad]
  double convergence_m = 1e-4;                    ///< stop once an update moves a point 10 m away less [m]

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

  /// Aligns `sweep` (deskewed with the INS poses) to the map so far, adds the corrected points
  /// to the map and returns the correction. The first sweep, or one with too few matches,
  /// keeps the identity.
  RefineResult refine(const DeskewedSweep& sweep);

 private:
  struct Voxel {
    std::vector<Eigen::Vector3f> points;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    bool planar = false;
    bool dirty = true;
  };
  const Voxel* planeAt(const Eigen::Vector3d& p_map);
  void fitPlane(Voxel& voxel) const;
  void addToMap(const DeskewedSweep& sweep, const Eigen::Isometry3d& T_correction);

  RefineParams params_;
  float inverse_voxel_ = 1.0F;
  std::unordered_map<VoxelKey, Voxel, VoxelKeyHash> voxels_;
};

}  // namespace duloc::mapbuild
