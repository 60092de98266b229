// The IMU simulator: rate and stamps, gravity at rest, noise statistics against the configured
// densities, saturation, dropouts, stamp jitter, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "duloc/sim/motion/imu_model.hpp"
#include "duloc/sim/motion/imu_simulator.hpp"
#include "motion_test_scenes.hpp"

namespace duloc::sim {
namespace {

using testing::gridGraph;

constexpr StampNs kT0 = 1'700'000'000'000'000'000LL;
constexpr double kG = 9.80665;

ImuNoise silentNoise() {
  ImuNoise n;
  n.gyro_noise_density = n.accel_noise_density = 0.0;
  n.gyro_bias_random_walk = n.accel_bias_random_walk = 0.0;
  n.gyro_initial_bias_sigma = n.accel_initial_bias_sigma = 0.0;
  return n;
}

// A vehicle that stays at rest for the whole duration (its initial rest outlasts it).
VehicleTrajectory restingTrajectory(const Terrain& terrain, double duration) {
  RouteParams route;
  route.initial_rest_s = duration + 10.0;
  return planVehicleTrajectory(gridGraph(3, 3, 60.0), terrain, VehicleRig{}, MotionLimits{},
                               duration, 1, 4, route);
}

VehicleTrajectory drivingTrajectory(double duration) {
  return planVehicleTrajectory(gridGraph(4, 4, 60.0), testing::portTerrain(), VehicleRig{},
                               MotionLimits{}, duration, 5, 0);
}

double stddev(const std::vector<double>& x) {
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double sum = 0.0;
  for (double v : x) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(x.size() - 1));
}

TEST(ImuSimulator, HundredHertzWithExactSpacing) {
  const VehicleTrajectory traj = drivingTrajectory(30.0);
  ImuSimulator sim(traj, VehicleRig{}, ImuSimulatorParams{}, 1, kT0);
  const std::vector<ImuSample> samples = sim.generateAll();
  const auto in_window = std::count_if(samples.begin(), samples.end(), [](const ImuSample& s) {
    return s.stamp >= kT0 + 5 * kNsPerSecond && s.stamp < kT0 + 15 * kNsPerSecond;
  });
  EXPECT_EQ(in_window, 1000);
  EXPECT_EQ(samples.size(), 3001u);  // [0, 30] s inclusive
  EXPECT_EQ(samples.front().stamp, kT0);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    EXPECT_EQ(samples[i].stamp - samples[i - 1].stamp, 10'000'000) << i;
  }
}

TEST(ImuSimulator, StreamingEqualsBatch) {
  const VehicleTrajectory traj = drivingTrajectory(20.0);
  ImuSimulator batch(traj, VehicleRig{}, ImuSimulatorParams{}, 9, kT0);
  ImuSimulator stream(traj, VehicleRig{}, ImuSimulatorParams{}, 9, kT0);
  const std::vector<ImuSample> all = batch.generateAll();
  std::vector<ImuSample> chunks;
  for (double t = 0.1; t < 25.0; t += 0.1) {
    const std::vector<ImuSample> part = stream.generateUntil(t);
    chunks.insert(chunks.end(), part.begin(), part.end());
  }
  ASSERT_EQ(all.size(), chunks.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].stamp, chunks[i].stamp);
    EXPECT_EQ(all[i].linear_acceleration, chunks[i].linear_acceleration);
  }
}

TEST(ImuSimulator, GravityAtRestOnFlatGround) {
  const VehicleTrajectory traj = restingTrajectory(testing::flatTerrain(), 10.0);
  VehicleRig rig;
  rig.imu.gyro_initial_bias_sigma = rig.imu.accel_initial_bias_sigma = 0.0;
  ImuSimulator sim(traj, rig, ImuSimulatorParams{}, 3, kT0);
  const std::vector<ImuSample> samples = sim.generateAll();
  const double sigma = rig.imu.accel_noise_density * std::sqrt(rig.imu.rate_hz);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const ImuSample& s : samples) {
    EXPECT_NEAR(s.linear_acceleration.norm(), kG, 5.0 * sigma);
    EXPECT_GT(s.linear_acceleration.z(), kG - 5.0 * sigma);  // along +z of the imu
    EXPECT_LT(s.angular_velocity.norm(),
              5.0 * rig.imu.gyro_noise_density * std::sqrt(rig.imu.rate_hz) * std::sqrt(3.0));
    mean += s.linear_acceleration;
  }
  mean /= static_cast<double>(samples.size());
  // Mean within a few standard errors plus the bias walk over 10 s.
  const double tolerance = 5.0 * sigma / std::sqrt(static_cast<double>(samples.size())) +
                           5.0 * rig.imu.accel_bias_random_walk * std::sqrt(10.0);
  EXPECT_LT((mean - Eigen::Vector3d(0.0, 0.0, kG)).norm(), tolerance) << mean.transpose();
}

TEST(ImuSimulator, TiltedMountSeesGravityInItsOwnAxes) {
  const VehicleTrajectory traj = restingTrajectory(testing::flatTerrain(), 2.0);
  VehicleRig rig;
  rig.imu = silentNoise();
  rig.T_lidar_imu.linear() =
      Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  ImuSimulator sim(traj, rig, ImuSimulatorParams{}, 3, kT0);
  // imu z points along lidar -y, imu y along lidar +z: gravity's reaction reads along +y of the
  // imu.
  for (const ImuSample& s : sim.generateAll()) {
    EXPECT_LT((s.linear_acceleration - Eigen::Vector3d(0.0, kG, 0.0)).norm(), 1e-9);
  }
}

TEST(ImuSimulator, NoiseMatchesConfiguredDensities) {
  const VehicleTrajectory traj = restingTrajectory(testing::portTerrain(), 100.0);
  VehicleRig rig;
  rig.imu.gyro_bias_random_walk = rig.imu.accel_bias_random_walk = 0.0;
  rig.imu.gyro_initial_bias_sigma = rig.imu.accel_initial_bias_sigma = 0.0;
  ImuSimulator sim(traj, rig, ImuSimulatorParams{}, 21, kT0);
  const std::vector<ImuSample> samples = sim.generateAll();
  const ImuSample ideal = idealImu(traj.at(0.0), rig.T_lidar_imu, standardGravity());
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> gyro, accel;
    for (const ImuSample& s : samples) {
      gyro.push_back(s.angular_velocity[axis] - ideal.angular_velocity[axis]);
      accel.push_back(s.linear_acceleration[axis] - ideal.linear_acceleration[axis]);
    }
    EXPECT_NEAR(stddev(gyro), rig.imu.gyro_noise_density * std::sqrt(rig.imu.rate_hz),
                0.1 * rig.imu.gyro_noise_density * std::sqrt(rig.imu.rate_hz));
    EXPECT_NEAR(stddev(accel), rig.imu.accel_noise_density * std::sqrt(rig.imu.rate_hz),
                0.1 * rig.imu.accel_noise_density * std::sqrt(rig.imu.rate_hz));
  }
}

TEST(ImuSimulator, BiasRandomWalkMatchesConfiguredRate) {
  const VehicleTrajectory traj = restingTrajectory(testing::portTerrain(), 100.0);
  VehicleRig rig;
  rig.imu = silentNoise();
  rig.imu.gyro_bias_random_walk = 2.0e-5;
  rig.imu.accel_bias_random_walk = 4.0e-4;
  ImuSimulator sim(traj, rig, ImuSimulatorParams{}, 8, kT0);
  const std::vector<ImuSample> samples = sim.generateAll();
  const double dt = 1.0 / rig.imu.rate_hz;
  std::vector<double> gyro_steps, accel_steps;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      gyro_steps.push_back(samples[i].angular_velocity[axis] -
                           samples[i - 1].angular_velocity[axis]);
      accel_steps.push_back(samples[i].linear_acceleration[axis] -
                            samples[i - 1].linear_acceleration[axis]);
    }
  }
  EXPECT_NEAR(stddev(gyro_steps), rig.imu.gyro_bias_random_walk * std::sqrt(dt),
              0.1 * rig.imu.gyro_bias_random_walk * std::sqrt(dt));
  EXPECT_NEAR(stddev(accel_steps), rig.imu.accel_bias_random_walk * std::sqrt(dt),
              0.1 * rig.imu.accel_bias_random_walk * std::sqrt(dt));
}

TEST(ImuSimulator, InitialBiasSpreadOverSeeds) {
  const VehicleTrajectory traj = restingTrajectory(testing::flatTerrain(), 0.05);
  VehicleRig rig;
  rig.imu = silentNoise();
  rig.imu.gyro_initial_bias_sigma = 2.0e-3;
  rig.imu.accel_initial_bias_sigma = 5.0e-2;
  const ImuSample ideal = idealImu(traj.at(0.0), rig.T_lidar_imu, standardGravity());
  std::vector<double> gyro, accel;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    ImuSimulator sim(traj, rig, ImuSimulatorParams{}, seed, kT0);
    const ImuSample first = sim.generateUntil(0.001).front();
    for (int axis = 0; axis < 3; ++axis) {
      gyro.push_back(first.angular_velocity[axis] - ideal.angular_velocity[axis]);
      accel.push_back(first.linear_acceleration[axis] - ideal.linear_acceleration[axis]);
    }
  }
  EXPECT_NEAR(stddev(gyro), 2.0e-3, 0.1 * 2.0e-3);
  EXPECT_NEAR(stddev(accel), 5.0e-2, 0.1 * 5.0e-2);
}

TEST(ImuSimulator, SaturationClipsEachAxis) {
  const VehicleTrajectory traj = restingTrajectory(testing::flatTerrain(), 1.0);
  VehicleRig rig;
  rig.imu.accel_range = 9.0;  // below gravity
  ImuSimulator sim(traj, rig, ImuSimulatorParams{}, 1, kT0);
  const std::vector<ImuSample> samples = sim.generateAll();
  for (const ImuSample& s : samples) {
    EXPECT_LE(s.linear_acceleration.cwiseAbs().maxCoeff(), 9.0);
    EXPECT_DOUBLE_EQ(s.linear_acceleration.z(), 9.0);
  }
  EXPECT_EQ(sim.saturatedCount(), samples.size());
  ImuSimulator normal(traj, VehicleRig{}, ImuSimulatorParams{}, 1, kT0);
  normal.generateAll();
  EXPECT_EQ(normal.saturatedCount(), 0u);
}

TEST(ImuSimulator, DropoutRemovesExactlyItsSamples) {
  const VehicleTrajectory traj = drivingTrajectory(20.0);
  ImuSimulatorParams faulty;
  faulty.faults.dropouts = {{3.0, 0.5}, {12.345, 1.0}};
  const std::vector<ImuSample> clean =
      ImuSimulator(traj, VehicleRig{}, ImuSimulatorParams{}, 4, kT0).generateAll();
  const std::vector<ImuSample> lossy =
      ImuSimulator(traj, VehicleRig{}, faulty, 4, kT0).generateAll();
  const auto dropped = [](StampNs stamp) {
    const double t = toSeconds(stamp - kT0);
    return (t >= 3.0 - 1e-9 && t < 3.5 - 1e-9) || (t >= 12.345 && t < 13.345);
  };
  std::vector<ImuSample> expected;
  std::copy_if(clean.begin(), clean.end(), std::back_inserter(expected),
               [&](const ImuSample& s) { return !dropped(s.stamp); });
  EXPECT_EQ(clean.size() - lossy.size(), 50u + 100u);
  ASSERT_EQ(lossy.size(), expected.size());
  for (std::size_t i = 0; i < lossy.size(); ++i) {
    EXPECT_EQ(lossy[i].stamp, expected[i].stamp);
    EXPECT_EQ(lossy[i].angular_velocity, expected[i].angular_velocity);
    EXPECT_EQ(lossy[i].linear_acceleration, expected[i].linear_acceleration);
  }
}

TEST(ImuSimulator, JitterHasTheConfiguredSpreadAndReorders) {
  const VehicleTrajectory traj = drivingTrajectory(60.0);
  ImuSimulatorParams params;
  params.faults.stamp_jitter_sigma_s = 0.005;
  const std::vector<ImuSample> clean =
      ImuSimulator(traj, VehicleRig{}, ImuSimulatorParams{}, 6, kT0).generateAll();
  const std::vector<ImuSample> jittered =
      ImuSimulator(traj, VehicleRig{}, params, 6, kT0).generateAll();
  ASSERT_EQ(clean.size(), jittered.size());
  std::vector<double> errors;
  int backwards = 0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    errors.push_back(toSeconds(jittered[i].stamp - clean[i].stamp));
    EXPECT_EQ(jittered[i].linear_acceleration, clean[i].linear_acceleration)
        << "only the stamp moves";
    if (i > 0 && jittered[i].stamp <= jittered[i - 1].stamp) ++backwards;
  }
  EXPECT_NEAR(stddev(errors), 0.005, 0.0005);
  EXPECT_GT(backwards, 0);

  // A coarse driver clock turns jitter into duplicate stamps.
  params.faults.stamp_resolution_ns = 10'000'000;
  const std::vector<ImuSample> coarse =
      ImuSimulator(traj, VehicleRig{}, params, 6, kT0).generateAll();
  int duplicates = 0;
  for (std::size_t i = 0; i < coarse.size(); ++i) {
    EXPECT_EQ(coarse[i].stamp % 10'000'000, 0);
    if (i > 0 && coarse[i].stamp == coarse[i - 1].stamp) ++duplicates;
  }
  EXPECT_GT(duplicates, 0);
}

TEST(ImuSimulator, DeterministicForASeed) {
  const VehicleTrajectory traj = drivingTrajectory(10.0);
  const std::vector<ImuSample> a =
      ImuSimulator(traj, VehicleRig{}, ImuSimulatorParams{}, 12, kT0).generateAll();
  const std::vector<ImuSample> b =
      ImuSimulator(traj, VehicleRig{}, ImuSimulatorParams{}, 12, kT0).generateAll();
  const std::vector<ImuSample> c =
      ImuSimulator(traj, VehicleRig{}, ImuSimulatorParams{}, 13, kT0).generateAll();
  ASSERT_EQ(a.size(), b.size());
  int differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].linear_acceleration, b[i].linear_acceleration);
    EXPECT_EQ(a[i].angular_velocity, b[i].angular_velocity);
    if (a[i].linear_acceleration != c[i].linear_acceleration) ++differing;
  }
  EXPECT_EQ(differing, static_cast<int>(a.size()));
}

TEST(ImuSimulator, BadParametersThrow) {
  const VehicleTrajectory traj = drivingTrajectory(1.0);
  VehicleRig rig;
  rig.imu.rate_hz = 0.0;
  EXPECT_THROW(ImuSimulator(traj, rig, ImuSimulatorParams{}, 1, kT0), std::invalid_argument);
  ImuSimulatorParams params;
  params.faults.dropouts = {{1.0, -1.0}};
  EXPECT_THROW(ImuSimulator(traj, VehicleRig{}, params, 1, kT0), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::sim
