// The filter state of paper eq. (1) on its manifold, with boxplus / boxminus (eq. (3)).
//   x = (R_map_imu, p_map_imu, v_map, w, a, b_w, b_a, g_map, R_imu_lidar, p_imu_lidar)
// w and a are the bias-free body angular velocity and specific force (Point-LIO form, see
// docs/ESTIMATOR.md). Gravity lives on the 2-sphere of fixed norm (as FAST-LIO2), so the error
// state has 29 dimensions: 3 per rotation/vector block, 2 for gravity.
#pragma once

#include <Eigen/Core>

namespace duloc::core {

/// Offsets of each block in the 29-dimensional error state.
struct ErrorIndex {
  static constexpr int kRotation = 0;               ///< dtheta of R_map_imu (right perturbation)
  static constexpr int kPosition = 3;               ///< p_map_imu [m]
  static constexpr int kVelocity = 6;               ///< v_map [m/s]
  static constexpr int kAngularVelocity = 9;        ///< w [rad/s]
  static constexpr int kAcceleration = 12;          ///< a, specific force in imu [m/s^2]
  static constexpr int kGyroBias = 15;              ///< b_w [rad/s]
  static constexpr int kAccelBias = 18;             ///< b_a [m/s^2]
  static constexpr int kGravity = 21;               ///< 2-dof tangent of g_map on its sphere
  static constexpr int kExtrinsicRotation = 23;     ///< dtheta of R_imu_lidar
  static constexpr int kExtrinsicTranslation = 26;  ///< p_imu_lidar [m]
  static constexpr int kDim = 29;
};

using ErrorVector = Eigen::Matrix<double, ErrorIndex::kDim, 1>;
using ErrorMatrix = Eigen::Matrix<double, ErrorIndex::kDim, ErrorIndex::kDim>;

struct State {
  Eigen::Matrix3d R_map_imu = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_map_imu = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_map = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_imu = Eigen::Vector3d::Zero();  ///< bias-free angular velocity [rad/s]
  Eigen::Vector3d a_imu = Eigen::Vector3d(0.0, 0.0, 9.80665);  ///< bias-free specific force [m/s^2]
  Eigen::Vector3d b_w = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d g_map = Eigen::Vector3d(0.0, 0.0, -9.80665);  ///< norm kept fixed
  Eigen::Matrix3d R_imu_lidar = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_imu_lidar = Eigen::Vector3d::Zero();

  /// eq. (3): x boxplus dx. Rotations R * Exp(dtheta), gravity rotated on its sphere, vectors add.
  State boxplus(const ErrorVector& dx) const;
  /// x boxminus other: the dx with other.boxplus(dx) == *this (for small differences).
  ErrorVector boxminus(const State& other) const;
};

/// A 3x2 orthonormal basis of the plane tangent to the sphere at g (columns orthogonal to g).
Eigen::Matrix<double, 3, 2> gravityTangentBasis(const Eigen::Vector3d& g);

/// The rotation of the sphere that moves g by the tangent step delta: Exp(B(g) delta).
Eigen::Matrix3d gravityStepRotation(const Eigen::Vector3d& g, const Eigen::Vector2d& delta);

}  // namespace duloc::core
