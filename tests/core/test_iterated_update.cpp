// The iterated update (eqs. (6)-(7)) on synthetic planes: it converges from a rough prior, stacks
// both maps in one update, shrugs off gross outliers, and reports a degenerate scene.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "duloc/core/iterated_update.hpp"
#include "duloc/core/so3.hpp"

namespace duloc::core {
namespace {

struct Scene {
  std::vector<Eigen::Vector3d> p_lidar;
  std::vector<int> plane_of_point;
  std::vector<MapPlane> planes;
};

/// A street between two walls with a cross wall ahead: ground z = 0, walls y = +-6, wall x = 30.
Scene makeScene(const State& truth, bool with_cross_wall, std::mt19937& rng) {
  Scene scene;
  scene.planes = {{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()},
                  {Eigen::Vector3d::UnitY(), Eigen::Vector3d(0, 6, 0)},
                  {-Eigen::Vector3d::UnitY(), Eigen::Vector3d(0, -6, 0)},
                  {-Eigen::Vector3d::UnitX(), Eigen::Vector3d(30, 0, 0)}};
  std::uniform_real_distribution<double> along(-20.0, 25.0);
  std::uniform_real_distribution<double> across(-5.5, 5.5);
  std::uniform_real_distribution<double> up(0.2, 4.0);
  std::normal_distribution<double> noise(0.0, 0.01);
  const int planes = with_cross_wall ? 4 : 3;
  for (int i = 0; i < 2000; ++i) {
    const int plane = i % planes;
    Eigen::Vector3d p_map;
    if (plane == 0) p_map = Eigen::Vector3d(along(rng), across(rng), 0.0);
    if (plane == 1) p_map = Eigen::Vector3d(along(rng), 6.0, up(rng));
    if (plane == 2) p_map = Eigen::Vector3d(along(rng), -6.0, up(rng));
    if (plane == 3) p_map = Eigen::Vector3d(30.0, across(rng), up(rng));
    p_map += noise(rng) * scene.planes[static_cast<std::size_t>(plane)].normal;
    const Eigen::Vector3d p_imu = truth.R_map_imu.transpose() * (p_map - truth.p_map_imu);
    scene.p_lidar.push_back(truth.R_imu_lidar.transpose() * (p_imu - truth.p_imu_lidar));
    scene.plane_of_point.push_back(plane);
  }
  return scene;
}

State truthState() {
  State truth;
  truth.R_map_imu = expSO3(Eigen::Vector3d(0.01, -0.02, 0.3));
  truth.p_map_imu = Eigen::Vector3d(1.0, 0.5, 1.2);
  truth.p_imu_lidar = Eigen::Vector3d(0.6, -0.2, -0.35);
  return truth;
}

ErrorMatrix priorCovariance() {
  ErrorMatrix P = ErrorMatrix::Identity() * 1e-4;
  P.block<3, 3>(ErrorIndex::kRotation, ErrorIndex::kRotation) *= 100.0;
  P.block<3, 3>(ErrorIndex::kPosition, ErrorIndex::kPosition) *= 2500.0;  // 0.5 m
  P.block<3, 3>(ErrorIndex::kExtrinsicRotation, ErrorIndex::kExtrinsicRotation) *= 0.01;
  P.block<3, 3>(ErrorIndex::kExtrinsicTranslation, ErrorIndex::kExtrinsicTranslation) *= 0.01;
  return P;
}

AssociateFunction associateWith(const Scene& scene, int outlier_every) {
  return [&scene, outlier_every](const State&, std::vector<PlaneMatch>& matches) {
    for (std::size_t i = 0; i < scene.p_lidar.size(); ++i) {
      PlaneMatch match;
      match.p_lidar = scene.p_lidar[i];
      match.plane = scene.planes[static_cast<std::size_t>(scene.plane_of_point[i])];
      match.sigma = 0.03;
      match.source = i % 2 == 0 ? MapSource::kPrior : MapSource::kLocal;  // eq. (7): both maps
      if (outlier_every > 0 && i % static_cast<std::size_t>(outlier_every) == 0) {
        match.plane.point +=
            1.5 * match.plane.normal;  // a point on a moving truck, matched to a wall
      }
      matches.push_back(match);
    }
  };
}

TEST(IteratedUpdate, ConvergesFromARoughPrior) {
  std::mt19937 rng(1);
  const State truth = truthState();
  const Scene scene = makeScene(truth, true, rng);
  State x = truth;
  x.p_map_imu += Eigen::Vector3d(0.3, -0.2, 0.1);
  x.R_map_imu = x.R_map_imu * expSO3(Eigen::Vector3d(0.0, 0.0, 0.035));  // 2 deg
  ErrorMatrix P = priorCovariance();
  IteratedUpdateParams params;
  params.max_iterations = 8;
  const UpdateReport report = iteratedUpdate(x, P, associateWith(scene, 0), params);
  EXPECT_TRUE(report.converged);
  EXPECT_LT((x.p_map_imu - truth.p_map_imu).norm(), 0.01);
  EXPECT_LT(logSO3(truth.R_map_imu.transpose() * x.R_map_imu).norm(), 0.001);
  EXPECT_EQ(report.matches[0], 1000);
  EXPECT_EQ(report.matches[1], 1000);
  EXPECT_LT(report.residual_rms[0], 0.02);
  const double position_variance =
      P.block<3, 3>(ErrorIndex::kPosition, ErrorIndex::kPosition).trace();
  EXPECT_LT(position_variance, 1e-3);
}

TEST(IteratedUpdate, GrossOutliersDoNotDragThePose) {
  std::mt19937 rng(2);
  const State truth = truthState();
  const Scene scene = makeScene(truth, true, rng);
  State x = truth;
  x.p_map_imu += Eigen::Vector3d(0.1, 0.1, 0.0);
  ErrorMatrix P = priorCovariance();
  IteratedUpdateParams params;
  params.max_iterations = 8;
  const UpdateReport report =
      iteratedUpdate(x, P, associateWith(scene, 5), params);  // 20 % outliers
  EXPECT_LT((x.p_map_imu - truth.p_map_imu).norm(), 0.05);
  EXPECT_LT(report.inliers[0] + report.inliers[1], 1700);
}

TEST(IteratedUpdate, ReportsTheDegenerateDirection) {
  std::mt19937 rng(3);
  const State truth = truthState();
  const Scene street = makeScene(truth, false, rng);  // nothing constrains x along the street
  State x = truth;
  ErrorMatrix P = priorCovariance();
  const UpdateReport report =
      iteratedUpdate(x, P, associateWith(street, 0), IteratedUpdateParams{});
  EXPECT_LT(report.min_position_information, 1.0);
  EXPECT_GT(std::abs(report.weakest_direction.x()), 0.99);
  const Scene closed = makeScene(truth, true, rng);
  State y = truth;
  ErrorMatrix Q = priorCovariance();
  const UpdateReport closed_report =
      iteratedUpdate(y, Q, associateWith(closed, 0), IteratedUpdateParams{});
  EXPECT_GT(closed_report.min_position_information, 1e4);
}

/// The update written out as in the notes, every inverse explicit: per iterate the dense H over all
/// 29 columns, P_k = J^-1 P J^-T with J^-1 = Jr(dtheta) on both rotation blocks, and the gain form.
/// Huber weights are left out (the caller sets huber_k beyond every residual).
ErrorMatrix referenceUpdate(State& x, const ErrorMatrix& P, const Scene& scene,
                            const IteratedUpdateParams& params) {
  const State x_prior = x;
  std::vector<PlaneMatch> matches;
  associateWith(scene, 0)(x, matches);
  ErrorMatrix A = ErrorMatrix::Identity();
  for (int k = 0; k < params.max_iterations; ++k) {
    Eigen::Matrix<double, Eigen::Dynamic, ErrorIndex::kDim> H(
        static_cast<Eigen::Index>(matches.size()), ErrorIndex::kDim);
    Eigen::VectorXd r(H.rows());
    Eigen::VectorXd R_inv(H.rows());
    for (Eigen::Index i = 0; i < H.rows(); ++i) {
      const PlaneMatch& m = matches[static_cast<std::size_t>(i)];
      const PlaneJacobian J = pointToPlaneJacobian(x, m.p_lidar, m.plane);
      H.row(i).setZero();
      for (int b = 0; b < 4; ++b)
        H.row(i).segment<3>(kPlaneJacobianBlocks[b]) = J.segment<3>(3 * b);
      r(i) = -pointToPlaneDistance(x, m.p_lidar, m.plane);
      R_inv(i) = 1.0 / (m.sigma * m.sigma);
    }
    const ErrorVector dx = x.boxminus(x_prior);
    ErrorMatrix J_inv = ErrorMatrix::Identity();
    for (const int b : {ErrorIndex::kRotation, ErrorIndex::kExtrinsicRotation}) {
      J_inv.block<3, 3>(b, b) = rightJacobianSO3(dx.segment<3>(b));
    }
    const ErrorMatrix P_k = J_inv * P * J_inv.transpose();
    const ErrorMatrix P_k_inv = P_k.inverse();
    A = H.transpose() * R_inv.asDiagonal() * H + P_k_inv;
    const ErrorVector step =
        A.inverse() * (H.transpose() * R_inv.asDiagonal() * r - P_k_inv * (J_inv * dx));
    x = x.boxplus(step);
    if (step.segment<3>(ErrorIndex::kRotation).norm() < params.converged_rotation &&
        step.segment<3>(ErrorIndex::kPosition).norm() < params.converged_translation) {
      break;
    }
  }
  const ErrorMatrix P_post = A.inverse();
  return 0.5 * (P_post + P_post.transpose());
}

TEST(IteratedUpdate, MatchesTheUpdateWrittenOutWithExplicitInverses) {
  std::mt19937 rng(4);
  const State truth = truthState();
  const Scene scene = makeScene(truth, true, rng);
  State start = truth;  // off in pose and in both extrinsic blocks: every Jr block of J^-1 is used
  start.p_map_imu += Eigen::Vector3d(0.25, -0.15, 0.05);
  start.R_map_imu = start.R_map_imu * expSO3(Eigen::Vector3d(0.01, -0.005, 0.03));
  start.R_imu_lidar = start.R_imu_lidar * expSO3(Eigen::Vector3d(-0.004, 0.006, 0.01));
  start.p_imu_lidar += Eigen::Vector3d(0.02, 0.01, -0.01);
  IteratedUpdateParams params;
  params.max_iterations = 5;
  params.huber_k[0] = params.huber_k[1] = 1e9;
  State x = start;
  ErrorMatrix P = priorCovariance();
  const UpdateReport report = iteratedUpdate(x, P, associateWith(scene, 0), params);
  State x_ref = start;
  const ErrorMatrix P_ref = referenceUpdate(x_ref, priorCovariance(), scene, params);
  ASSERT_GE(report.iterations, 2);
  EXPECT_LT(x.boxminus(x_ref).norm(), 1e-9);
  EXPECT_LT((P - P_ref).norm() / P_ref.norm(), 1e-8);
}

TEST(IteratedUpdate, NoMatchesLeavesTheStateAlone) {
  State x = truthState();
  ErrorMatrix P = priorCovariance();
  const ErrorMatrix before = P;
  const UpdateReport report = iteratedUpdate(
      x, P, [](const State&, std::vector<PlaneMatch>&) {}, IteratedUpdateParams{});
  EXPECT_EQ(report.iterations, 0);
  EXPECT_EQ((P - before).norm(), 0.0);
}

}  // namespace
}  // namespace duloc::core
