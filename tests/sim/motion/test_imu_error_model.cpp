// The datasheet IMU error model: the Allan deviation at 1 s is the white noise, the bias
// instability plateau is the datasheet's in-run stability, scale factor, misalignment and turn-on
// bias have their sigma over many IMUs, vibration grows with speed, and without the model the
// simulator is today's.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "duloc/sim/motion/imu_error_model.hpp"
#include "duloc/sim/motion/imu_simulator.hpp"

namespace duloc::sim {
namespace {

constexpr StampNs kT0 = 1'700'000'000'000'000'000LL;

// A hand-made trajectory that stands still at the origin for `duration` seconds.
VehicleTrajectory standing(double duration) {
  const auto samples = static_cast<std::size_t>(std::ceil(duration)) + 2;
  return VehicleTrajectory(std::vector<VehicleTrajectory::Sample>(samples), 1.0, duration);
}

// Overlapping Allan deviation of rate samples at spacing dt, cluster time m dt, from the
// cumulative sum `theta` (theta[0] = 0, theta[k] = dt * sum of the first k samples).
double allanDeviation(const std::vector<double>& theta, double dt, std::size_t m) {
  const std::size_t n = theta.size() - 1;
  double sum = 0.0;
  std::size_t terms = 0;
  for (std::size_t k = 0; k + 2 * m <= n; ++k, ++terms) {
    const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
    sum += d * d;
  }
  const double tau = static_cast<double>(m) * dt;
  return std::sqrt(sum / (2.0 * tau * tau * static_cast<double>(terms)));
}

std::vector<double> cumulative(const std::vector<double>& rate, double dt) {
  std::vector<double> theta(rate.size() + 1, 0.0);
  for (std::size_t k = 0; k < rate.size(); ++k) theta[k + 1] = theta[k] + dt * rate[k];
  return theta;
}

TEST(ImuErrorModel, AllanDeviationAtOneSecondIsTheWhiteNoise) {
  const double duration = 1800.0;
  const VehicleTrajectory traj = standing(duration);
  VehicleRig rig;
  rig.imu = adis16470Datasheet();
  ImuSimulatorParams params;
  params.errors = adis16470ErrorModel();
  const std::vector<ImuSample> samples = ImuSimulator(traj, rig, params, 3, kT0).generateAll();
  const double dt = 1.0 / rig.imu.rate_hz;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> gyro, accel;
    for (const ImuSample& s : samples) {
      gyro.push_back(s.angular_velocity(axis));
      accel.push_back(s.linear_acceleration(axis));
    }
    // ADEV(tau) = N / sqrt(tau) for white noise of density N; 1800 s gives ~2 % scatter at 1 s.
    EXPECT_NEAR(allanDeviation(cumulative(gyro, dt), dt, 100), rig.imu.gyro_noise_density,
                0.08 * rig.imu.gyro_noise_density)
        << axis;
    EXPECT_NEAR(allanDeviation(cumulative(accel, dt), dt, 100), rig.imu.accel_noise_density,
                0.08 * rig.imu.accel_noise_density)
        << axis;
  }
}

TEST(ImuErrorModel, BiasInstabilityPlateauIsTheDatasheetFigure) {
  // Four hours at rest, the process plus the datasheet's white noise, three axes pooled.
  const ImuErrorModel model = adis16470ErrorModel();
  const ImuNoise datasheet = adis16470Datasheet();
  const double dt = 1.0 / datasheet.rate_hz;
  const auto n = static_cast<std::size_t>(4.0 * 3600.0 / dt);
  ImuErrorProcess process(model, datasheet.rate_hz, 11);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::array<std::vector<double>, 3> rate;
  for (auto& r : rate) r.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    process.apply(w, f, 0.0);
    for (int a = 0; a < 3; ++a)
      rate[a].push_back(w(a) + datasheet.gyro_noise_density / std::sqrt(dt) * normal(rng));
  }
  const double b = model.gyro.bias_instability;
  std::array<std::vector<double>, 3> theta;
  for (int a = 0; a < 3; ++a) theta[a] = cumulative(rate[a], dt);
  double low = 1e9;
  double high = 0.0;
  for (std::size_t m : {2000U, 5000U, 10000U, 20000U, 40000U, 60000U, 100000U}) {  // 20 s .. 1000 s
    double sum = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double adev = allanDeviation(theta[a], dt, m);
      sum += adev * adev;
    }
    const double adev = std::sqrt(sum / 3.0);
    low = std::min(low, adev);
    high = std::max(high, adev);
  }
  // The curve is flat within [0.7, 1.1] B from 20 s to 1000 s (white noise meets the Gauss-Markov
  // bump at 0.62 sigma_gm = B near 1.9 tau = 570 s); the bands leave room for ~10 % scatter.
  EXPECT_GT(low, 0.55 * b);
  EXPECT_LT(low, 0.95 * b);
  EXPECT_GT(high, 0.85 * b);
  EXPECT_LT(high, 1.3 * b);
}

TEST(ImuErrorModel, DrawnScaleMisalignmentAndTurnOnBiasHaveTheirSigma) {
  const ImuErrorModel model = adis16470ErrorModel();
  constexpr int kImus = 3000;
  double scale = 0.0, misalignment = 0.0, gyro_on = 0.0, accel_on = 0.0;
  for (int i = 0; i < kImus; ++i) {
    const ImuErrorProcess process(model, 100.0, 100 + static_cast<std::uint64_t>(i));
    const ImuDrawnErrors& e = process.drawn();
    const Eigen::Matrix3d d = e.gyro.scale_misalignment - Eigen::Matrix3d::Identity();
    scale += d.diagonal().squaredNorm();
    misalignment += d.squaredNorm() - d.diagonal().squaredNorm();
    gyro_on += e.gyro.turn_on_bias.squaredNorm();
    accel_on += e.accel.turn_on_bias.squaredNorm();
  }
  // 9000 (scale, biases) or 18000 (misalignment) draws: sigma within ~1 %; 5 % tolerance.
  EXPECT_NEAR(std::sqrt(scale / (3.0 * kImus)), model.gyro.scale_sigma,
              0.05 * model.gyro.scale_sigma);
  EXPECT_NEAR(std::sqrt(misalignment / (6.0 * kImus)), model.gyro.misalignment_sigma,
              0.05 * model.gyro.misalignment_sigma);
  EXPECT_NEAR(std::sqrt(gyro_on / (3.0 * kImus)), model.gyro.turn_on_bias_sigma,
              0.05 * model.gyro.turn_on_bias_sigma);
  EXPECT_NEAR(std::sqrt(accel_on / (3.0 * kImus)), model.accel.turn_on_bias_sigma,
              0.05 * model.accel.turn_on_bias_sigma);
}

TEST(ImuErrorModel, ScaleAndMisalignmentActOnTheReading) {
  ImuErrorModel model;  // only scale and misalignment
  model.gyro.scale_sigma = model.accel.scale_sigma = 0.01;
  model.gyro.misalignment_sigma = model.accel.misalignment_sigma = 0.01;
  ImuErrorProcess process(model, 100.0, 4);
  Eigen::Vector3d w(0.1, -0.2, 0.3);
  Eigen::Vector3d f(1.0, 2.0, -9.8);
  const Eigen::Vector3d w_true = w;
  const Eigen::Vector3d f_true = f;
  process.apply(w, f, 3.0);
  EXPECT_TRUE(w.isApprox(process.drawn().gyro.scale_misalignment * w_true, 1e-12));
  EXPECT_TRUE(f.isApprox(process.drawn().accel.scale_misalignment * f_true, 1e-12));
  EXPECT_FALSE(w.isApprox(w_true, 1e-6));
}

TEST(ImuErrorModel, VibrationRmsGrowsWithSpeed) {
  ImuErrorModel model;  // only vibration
  model.gyro.vibration_rms_per_speed = 0.01;
  model.accel.vibration_rms_per_speed = 0.05;
  for (double speed : {0.0, 2.0, 6.0}) {
    ImuErrorProcess process(model, 100.0, 8);
    double w_sum = 0.0, f_sum = 0.0, f_mean = 0.0;
    constexpr int kSamples = 200000;  // 2000 s; ~80k independent band samples
    for (int k = 0; k < kSamples; ++k) {
      Eigen::Vector3d w = Eigen::Vector3d::Zero();
      Eigen::Vector3d f = Eigen::Vector3d::Zero();
      process.apply(w, f, speed);
      w_sum += w.squaredNorm();
      f_sum += f.squaredNorm();
      f_mean += f.x();
    }
    const double w_rms = std::sqrt(w_sum / (3.0 * kSamples));
    const double f_rms = std::sqrt(f_sum / (3.0 * kSamples));
    EXPECT_NEAR(w_rms, 0.01 * speed, 0.03 * 0.01 * speed + 1e-15) << speed;
    EXPECT_NEAR(f_rms, 0.05 * speed, 0.03 * 0.05 * speed + 1e-15) << speed;
    EXPECT_NEAR(f_mean / kSamples, 0.0, 0.02 * 0.05 * speed + 1e-15) << speed;
  }
}

TEST(ImuErrorModel, RejectsBadFigures) {
  ImuErrorModel model;
  model.gyro.scale_sigma = -1.0;
  EXPECT_THROW(ImuErrorProcess(model, 100.0, 1), std::invalid_argument);
  model = ImuErrorModel{};
  model.vibration_centre_hz = 60.0;  // above Nyquist at 100 Hz
  EXPECT_THROW(ImuErrorProcess(model, 100.0, 1), std::invalid_argument);
  model = ImuErrorModel{};
  model.accel.bias_correlation_time_s = 0.0;
  EXPECT_THROW(ImuErrorProcess(model, 100.0, 1), std::invalid_argument);
}

TEST(ImuErrorModel, OnlyWithTheModelTheReadingChanges) {
  // Without the model the stream is today's: the FleetSimulation hash test (test_sim_app) pins it.
  const VehicleTrajectory traj = standing(5.0);
  const VehicleRig rig;
  ImuSimulator plain(traj, rig, ImuSimulatorParams{}, 21, kT0);
  const std::vector<ImuSample> a = plain.generateAll();
  EXPECT_EQ(plain.drawnErrors(), nullptr);
  ImuSimulatorParams with;
  with.errors = adis16470ErrorModel();
  ImuSimulator modelled(traj, rig, with, 21, kT0);
  const std::vector<ImuSample> b = modelled.generateAll();
  ASSERT_NE(modelled.drawnErrors(), nullptr);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_NE(a[10].angular_velocity, b[10].angular_velocity);
  EXPECT_EQ(a[10].stamp, b[10].stamp);
}

}  // namespace
}  // namespace duloc::sim
