// The LiDAR-IMU extrinsic's start uncertainty: its tilt estimated (gravity observes it), its yaw
// and lever arm held near the drawing's; on a running estimator the held yaw stays where it was
// put.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/core/estimator.hpp"
#include "duloc/core/so3.hpp"
#include "synthetic_yard.hpp"

namespace duloc::core {
namespace {

using testing::SyntheticYard;
using I = ErrorIndex;

void drive(SyntheticYard& yard, Estimator& estimator) {
  while (auto frame = yard.next()) {
    if (const auto* start = std::get_if<InitialPose>(&*frame)) {
      estimator.setInitialPose(*start);
    } else if (const auto* imu = std::get_if<ImuSample>(&*frame)) {
      estimator.processImu(*imu);
    } else if (const auto* sweep = std::get_if<LidarSweep>(&*frame)) {
      estimator.processSweep(*sweep);
    }
  }
}

TEST(ExtrinsicUncertainty, TiltIsEstimatedYawAndLeverArmAreHeld) {
  const PriorMap prior = SyntheticYard::priorMap();
  EstimatorParams params;
  params.initial.extrinsic_rotation = 0.005;
  params.initial.extrinsic_yaw = 2e-4;
  Estimator estimator(params, &prior);
  SyntheticYard yard(3.0);
  drive(yard, estimator);
  ASSERT_TRUE(estimator.tracking());
  const ErrorMatrix& P = estimator.covariance();
  const int r = I::kExtrinsicRotation;
  // The held directions can only shrink from their start; the tilt keeps most of its 0.005 rad on
  // a vehicle that stands (nothing but gravity has observed it yet).
  EXPECT_LE(std::sqrt(P(r + 2, r + 2)), 2e-4 * (1.0 + 1e-9));
  EXPECT_GT(std::sqrt(P(r, r)), 10 * 2e-4);
  EXPECT_GT(std::sqrt(P(r + 1, r + 1)), 10 * 2e-4);
  EXPECT_LE(std::sqrt(P(I::kExtrinsicTranslation, I::kExtrinsicTranslation)),
            params.initial.extrinsic_translation * (1.0 + 1e-9));
  // The estimate's yaw against the nominal extrinsic stays within a few of its sigmas.
  const Eigen::Vector3d d =
      logSO3(params.T_imu_lidar.linear().transpose() * estimator.state().R_imu_lidar);
  EXPECT_LT(std::abs(d.z()), 3 * 2e-4);
}

TEST(ExtrinsicUncertainty, AYawLeftFreeStartsWithItsOwnSigma) {
  const PriorMap prior = SyntheticYard::priorMap();
  EstimatorParams params;
  params.initial.extrinsic_yaw = 0.005;
  Estimator estimator(params, &prior);
  SyntheticYard yard(1.5);
  drive(yard, estimator);
  ASSERT_TRUE(estimator.tracking());
  const int r = I::kExtrinsicRotation;
  EXPECT_GT(std::sqrt(estimator.covariance()(r + 2, r + 2)), 2e-4 * 10)
      << "the yaw's sigma comes from extrinsic_yaw";
}

}  // namespace
}  // namespace duloc::core
