// ImuNoiseEstimator: the IMU's in-vehicle noise from its readings, never below the datasheet.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "duloc/core/imu_noise_estimator.hpp"

namespace duloc::core {
namespace {

constexpr double kRateHz = 100.0;
const ImuSigma kFloor = (ImuSigma() << 0.0014, 0.0014, 0.0014, 0.006, 0.006, 0.006).finished();

/// Feeds `seconds` of readings a(t) + Gaussian noise (accel std accel_noise, gyro at the floor).
template <class Signal>
ImuSigma run(ImuNoiseEstimator& estimator, double seconds, double accel_noise, Signal signal,
             unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  ImuSigma sigma = kFloor;
  for (int k = 0; k < static_cast<int>(seconds * kRateHz); ++k) {
    const double t = k / kRateHz;
    const Eigen::Vector3d w(kFloor(0) * n(rng), kFloor(1) * n(rng), kFloor(2) * n(rng));
    const Eigen::Vector3d a = signal(t) + accel_noise * Eigen::Vector3d(n(rng), n(rng), n(rng));
    sigma = estimator.update(fromSeconds(t), w, a);
  }
  return sigma;
}

const auto kStanding = [](double) { return Eigen::Vector3d(0.0, 0.0, 9.81); };

TEST(ImuNoiseEstimator, BenchNoiseKeepsTheDatasheetFloor) {
  ImuNoiseEstimator estimator({}, kFloor);
  const ImuSigma sigma = run(estimator, 20.0, 0.5 * kFloor(3), kStanding);
  for (int i = 0; i < 6; ++i) EXPECT_GE(sigma(i), kFloor(i));
  EXPECT_LT(sigma(3), 1.1 * kFloor(3));
}

TEST(ImuNoiseEstimator, VibrationAboveTheDatasheetIsMeasured) {
  ImuNoiseEstimator estimator({}, kFloor);
  const ImuSigma sigma = run(estimator, 20.0, 0.25, kStanding);
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(sigma(i), 0.25, 0.03) << "axis " << i;
  EXPECT_LT(sigma(0), 2.0 * kFloor(0));  // the gyro's own noise stays at its floor
}

TEST(ImuNoiseEstimator, AResonanceOfTheChassisIsItsRms) {
  // A 20 Hz shake of amplitude 0.4 m/s^2 on x (rms 0.28), bench noise elsewhere.
  ImuNoiseEstimator estimator({}, kFloor);
  const ImuSigma sigma = run(estimator, 20.0, 0.0, [](double t) {
    return Eigen::Vector3d(0.4 * std::sin(2.0 * M_PI * 20.0 * t + 0.3), 0.0, 9.81);
  });
  EXPECT_NEAR(sigma(3), 0.4 / std::sqrt(2.0), 0.03);
  EXPECT_NEAR(sigma(4), kFloor(4), 1e-12);
}

TEST(ImuNoiseEstimator, TheVehiclesOwnAccelerationIsNotNoise) {
  // Accelerating and braking at 1 m/s^2 in a 10 s cycle (a port vehicle's), bench noise.
  ImuNoiseEstimator estimator({}, kFloor);
  const ImuSigma sigma = run(estimator, 30.0, kFloor(3), [](double t) {
    return Eigen::Vector3d(1.0 * std::sin(2.0 * M_PI * t / 10.0), 0.0, 9.81);
  });
  // The high-pass passes 0.13 of a 0.1 Hz signal: 0.09 m/s^2 of the 0.71 rms, a leak that errs on
  // the loose side (a looser IMU noise costs nothing measurable, a tighter one does: BENCHMARKS).
  EXPECT_NEAR(sigma(3), 0.089, 0.01);
}

TEST(ImuNoiseEstimator, DisabledGivesTheDatasheet) {
  ImuNoiseEstimatorParams params;
  params.enabled = false;
  ImuNoiseEstimator estimator(params, kFloor);
  EXPECT_EQ(run(estimator, 5.0, 0.3, kStanding), kFloor);
}

TEST(ImuNoiseEstimator, AGapRestartsTheMeanNotTheVariance) {
  ImuNoiseEstimator estimator({}, kFloor);
  const ImuSigma before = run(estimator, 10.0, 0.25, kStanding);
  // One reading 1 s later (after a dropout) at a very different value must not be taken as noise.
  const ImuSigma after =
      estimator.update(fromSeconds(11.0), Eigen::Vector3d::Zero(), Eigen::Vector3d(3.0, 0.0, 9.81));
  EXPECT_EQ(after, before);
}

TEST(ImuNoiseEstimator, BadParametersAreRefused) {
  ImuNoiseEstimatorParams params;
  params.mean_time_s = 0.0;
  EXPECT_THROW(ImuNoiseEstimator(params, kFloor), std::invalid_argument);
  EXPECT_THROW(ImuNoiseEstimator({}, ImuSigma::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::core
