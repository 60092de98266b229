// Running moments of the points in one voxel and the plane they fit (principal component
// analysis of their covariance), for the voxel-plane maps of the refiner and the head
// calibration. The moments are kept relative to a reference point near the voxel (its low
// corner): a kilometre of map coordinates would otherwise eat the variance's digits.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace duloc::mapbuild {

struct PlaneMoments {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();    ///< of the points relative to the reference [m]
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();  ///< sum of their outer products [m^2]
  std::uint32_t count = 0;

  void add(const Eigen::Vector3d& d) {
    sum += d;
    outer += d * d.transpose();
    ++count;
  }
};

struct PlaneFit {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< relative to the moments' reference [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< unit, the direction of least variance
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();  ///< of the covariance, ascending [m^2]

  /// rms distance of the points to the plane [m].
  double thickness() const;
};

/// The plane of at least three points' moments.
PlaneFit fitPlane(const PlaneMoments& moments);

}  // namespace duloc::mapbuild
