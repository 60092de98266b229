// Propagation of the state and its covariance (paper eqs. (3)-(5)).
#include "duloc/core/process_model.hpp"

#include "duloc/core/so3.hpp"

namespace duloc::core {
namespace {
using I = ErrorIndex;
}  // namespace

State predictState(const State& x, double dt, PropagationMode mode) {
  State next = x;
  next.R_map_imu = x.R_map_imu * expSO3(x.w_imu * dt);
  if (mode == PropagationMode::kImu) {
    // eq. (4): position with the half-acceleration term, velocity, rotation by w dt.
    const Eigen::Vector3d acceleration = x.R_map_imu * x.a_imu + x.g_map;
    next.p_map_imu = x.p_map_imu + x.v_map * dt + 0.5 * acceleration * dt * dt;
    next.v_map = x.v_map + acceleration * dt;
    return next;
  }
  // eq. (5), as a constant turn: the velocity turns with the body (exactly, so its norm holds),
  // the position follows the mean velocity of the step.
  next.v_map = expSO3(x.R_map_imu * x.w_imu * dt) * x.v_map;
  next.p_map_imu = x.p_map_imu + 0.5 * dt * (x.v_map + next.v_map);
  // Keep the specific force consistent with the motion, for when the IMU returns.
  next.a_imu =
      next.R_map_imu.transpose() * ((next.R_map_imu * x.w_imu).cross(next.v_map) - x.g_map);
  return next;
}

ErrorMatrix processJacobian(const State& x, double dt, PropagationMode mode) {
  ErrorMatrix F = ErrorMatrix::Identity();
  const Eigen::Vector3d w_dt = x.w_imu * dt;
  F.block<3, 3>(I::kRotation, I::kRotation) = expSO3(w_dt).transpose();
  F.block<3, 3>(I::kRotation, I::kAngularVelocity) = rightJacobianSO3(w_dt) * dt;
  F.block<3, 3>(I::kPosition, I::kVelocity) = Eigen::Matrix3d::Identity() * dt;
  const double half_dt2 = 0.5 * dt * dt;
  if (mode == PropagationMode::kConstantVelocity) {
    // v' = Exp(phi) v with phi = R w dt: dv' = Exp(phi) dv - Exp(phi) [v]x Jr(phi) dphi,
    // dphi = -R [w]x dt dtheta + R dt dw; p' = p + dt/2 (v + v').
    const Eigen::Vector3d phi = x.R_map_imu * x.w_imu * dt;
    const Eigen::Matrix3d turn = expSO3(phi);
    const Eigen::Matrix3d J_v_phi = -turn * hat(x.v_map) * rightJacobianSO3(phi);
    const Eigen::Matrix3d J_v_theta = J_v_phi * (-x.R_map_imu * hat(x.w_imu) * dt);
    const Eigen::Matrix3d J_v_w = J_v_phi * (x.R_map_imu * dt);
    F.block<3, 3>(I::kVelocity, I::kVelocity) = turn;
    F.block<3, 3>(I::kVelocity, I::kRotation) = J_v_theta;
    F.block<3, 3>(I::kVelocity, I::kAngularVelocity) = J_v_w;
    F.block<3, 3>(I::kPosition, I::kVelocity) = 0.5 * dt * (Eigen::Matrix3d::Identity() + turn);
    F.block<3, 3>(I::kPosition, I::kRotation) = 0.5 * dt * J_v_theta;
    F.block<3, 3>(I::kPosition, I::kAngularVelocity) = 0.5 * dt * J_v_w;
  } else {
    // d(R a + g): -R [a]x dtheta + R da - [g]x B(g) dg
    const Eigen::Matrix3d J_acc_theta = -x.R_map_imu * hat(x.a_imu);
    const Eigen::Matrix3d J_acc_a = x.R_map_imu;
    const Eigen::Matrix<double, 3, 2> J_acc_g = -hat(x.g_map) * gravityTangentBasis(x.g_map);
    F.block<3, 3>(I::kPosition, I::kRotation) = J_acc_theta * half_dt2;
    F.block<3, 3>(I::kPosition, I::kAcceleration) = J_acc_a * half_dt2;
    F.block<3, 2>(I::kPosition, I::kGravity) = J_acc_g * half_dt2;
    F.block<3, 3>(I::kVelocity, I::kRotation) = J_acc_theta * dt;
    F.block<3, 3>(I::kVelocity, I::kAcceleration) = J_acc_a * dt;
    F.block<3, 2>(I::kVelocity, I::kGravity) = J_acc_g * dt;
  }
  return F;
}

void propagate(State& x, ErrorMatrix& P, double dt, PropagationMode mode,
               const ProcessNoise& noise) {
  if (!(dt > 0.0)) return;
  const ErrorMatrix F = processJacobian(x, dt, mode);
  // F differs from the identity only in its rotation, position and velocity rows (eqs. (3)-(5)):
  // F P F^T through those 9 rows and columns, a third of the dense products' flops.
  constexpr int kMoved = 9;
  static_assert(I::kRotation == 0 && I::kPosition == 3 && I::kVelocity == 6,
                "moved blocks lead the error state");
  const Eigen::Matrix<double, kMoved, ErrorIndex::kDim> F_moved = F.topRows<kMoved>();
  ErrorMatrix FP = P;
  FP.topRows<kMoved>() = F_moved * P;
  P = FP;
  P.leftCols<kMoved>() = FP * F_moved.transpose();
  auto add = [&](int block, double density) {
    P.block<3, 3>(block, block) += Eigen::Matrix3d::Identity() * density * density * dt;
  };
  add(I::kAcceleration, noise.acceleration_walk);
  add(I::kGyroBias, noise.gyro_bias_walk);
  add(I::kAccelBias, noise.accel_bias_walk);
  if (mode == PropagationMode::kImu) {
    add(I::kAngularVelocity, noise.angular_velocity_walk);
  } else {
    // The IMU no longer measures w: it may only wander as fast as a vehicle's turn rate changes.
    add(I::kVelocity, noise.cv_velocity_walk);
    add(I::kAngularVelocity, noise.cv_angular_velocity_walk);
    // Without the IMU nothing observes a, the biases or gravity; their correlations with the pose
    // from before the outage would let LiDAR updates push them anywhere, to be paid for in a jump
    // when the IMU returns. Keep their variances, drop the correlations.
    for (int block : {I::kAcceleration, I::kGyroBias, I::kAccelBias}) {
      const Eigen::Matrix3d own = P.block<3, 3>(block, block);
      P.middleRows<3>(block).setZero();
      P.middleCols<3>(block).setZero();
      P.block<3, 3>(block, block) = own;
    }
    const Eigen::Matrix2d gravity = P.block<2, 2>(I::kGravity, I::kGravity);
    P.middleRows<2>(I::kGravity).setZero();
    P.middleCols<2>(I::kGravity).setZero();
    P.block<2, 2>(I::kGravity, I::kGravity) = gravity;
  }
  P = 0.5 * (P + P.transpose());
  x = predictState(x, dt, mode);
}

}  // namespace duloc::core
