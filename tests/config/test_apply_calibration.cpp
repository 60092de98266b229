// applyCalibration: the extrinsic and the IMU noise of the estimator from vehicle.yaml's values.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/config/apply_calibration.hpp"

namespace duloc::config {
namespace {

VehicleCalibration calibration() {
  VehicleCalibration c;
  c.imu.T_base_imu =
      Eigen::Translation3d(0.6, -0.2, -0.35) * Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ());
  c.imu.rate_hz = 400.0;
  c.imu.gyro_noise_density = 2.0e-3;
  c.imu.accel_noise_density = 3.0e-2;
  c.imu.gyro_bias_random_walk = 5.0e-5;
  c.imu.accel_bias_random_walk = 6.0e-4;
  return c;
}

TEST(ApplyCalibration, ExtrinsicIsTheInverseImuMount) {
  core::EstimatorParams p;
  const VehicleCalibration c = calibration();
  applyCalibration(p, c);
  EXPECT_TRUE((p.T_imu_lidar * c.imu.T_base_imu).isApprox(Eigen::Isometry3d::Identity(), 1e-12));
  EXPECT_TRUE(
      p.T_imu_lidar.translation().isApprox(c.imu.T_base_imu.inverse().translation(), 1e-12));
}

TEST(ApplyCalibration, ReadingNoiseIsDensityTimesSqrtRate) {
  core::EstimatorParams p;
  applyCalibration(p, calibration());
  EXPECT_DOUBLE_EQ(p.imu.gyro_noise, 2.0e-3 * 20.0);
  EXPECT_DOUBLE_EQ(p.imu.accel_noise, 3.0e-2 * 20.0);
  EXPECT_DOUBLE_EQ(p.process.gyro_bias_walk, 5.0e-5);
  EXPECT_DOUBLE_EQ(p.process.accel_bias_walk, 6.0e-4);
}

TEST(ApplyCalibration, LeavesTheVehicleMotionNoiseAndTheRestAlone) {
  core::EstimatorParams p;
  p.process.acceleration_walk = 7.5;
  p.imu.chi2_gate = 123.0;
  p.prior_sigma = 0.06;
  applyCalibration(p, calibration());
  EXPECT_EQ(p.process.acceleration_walk, 7.5);
  EXPECT_EQ(p.process.angular_velocity_walk, core::ProcessNoise{}.angular_velocity_walk);
  EXPECT_EQ(p.imu.chi2_gate, 123.0);
  EXPECT_EQ(p.imu.gyro_saturation, core::ImuMeasurementParams{}.gyro_saturation);
  EXPECT_EQ(p.prior_sigma, 0.06);
}

TEST(ApplyCalibration, NominalDatasheetGivesTheBuiltInFilterNoise) {
  // The simulated IGV's datasheet (1e-3 rad/s/sqrt(Hz), 1.5e-2 m/s^2/sqrt(Hz) at 100 Hz) is what
  // the built-in defaults were written for: applying it changes none of them.
  VehicleCalibration c;
  c.imu.rate_hz = 100.0;
  c.imu.gyro_noise_density = 1.0e-3;
  c.imu.accel_noise_density = 1.5e-2;
  c.imu.gyro_bias_random_walk = 2.0e-5;
  c.imu.accel_bias_random_walk = 4.0e-4;
  core::EstimatorParams p;
  applyCalibration(p, c);
  EXPECT_NEAR(p.imu.gyro_noise, core::ImuMeasurementParams{}.gyro_noise, 1e-15);
  EXPECT_NEAR(p.imu.accel_noise, core::ImuMeasurementParams{}.accel_noise, 1e-15);
}

TEST(ApplyCalibration, HeadsBecomeRingRangesWithTheirNominalMounts) {
  VehicleCalibration c = calibration();
  LidarHeadCalibration front;
  front.rings = 16;
  front.T_base_head =
      Eigen::Translation3d(7.2, 1.3, 1.05) * Eigen::AngleAxisd(0.78, Eigen::Vector3d::UnitZ());
  LidarHeadCalibration rear;
  rear.rings = 32;
  rear.T_base_head =
      Eigen::Translation3d(-7.2, -1.3, 1.05) * Eigen::AngleAxisd(-2.3, Eigen::Vector3d::UnitZ());
  c.heads = {front, rear};
  core::EstimatorParams p;
  p.heads.resize(5);  // replaced, not appended to
  applyCalibration(p, c);
  ASSERT_EQ(p.heads.size(), 2U);
  EXPECT_EQ(p.heads[0].first_ring, 0);
  EXPECT_EQ(p.heads[0].rings, 16);
  EXPECT_EQ(p.heads[1].first_ring, 16);  // HeadFusion puts head h's rings after head h-1's
  EXPECT_EQ(p.heads[1].rings, 32);
  EXPECT_TRUE(p.heads[1].T_base_head.isApprox(rear.T_base_head, 1e-12));
}

}  // namespace
}  // namespace duloc::config
