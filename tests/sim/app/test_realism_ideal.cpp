// `--realism ideal` is the world before the realism sources: a fixed-seed run hashes to the value
// recorded from the simulator before any source acted (IMU, ground truth, every head sweep), so
// the figures measured on it stay valid. Each sensor source on its own changes the output.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "duloc/sim/fleet_simulation.hpp"
#include "duloc/sim/motion/imu_error_model.hpp"

namespace duloc::sim {
namespace {

class Fnv1a {
 public:
  template <typename T>
  void add(const T& value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char b : bytes) hash_ = (hash_ ^ b) * 0x100000001b3ULL;
  }
  void add(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) add(v(i));
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

SimConfig smallDrive(const RealismSources& realism) {
  SimConfig config;
  config.world = "yard";
  config.seed = 5;
  config.vehicles = 2;
  config.duration_s = 1.5;
  config.out_dir = "unused";
  config.realism = realism;
  return config;
}

std::uint64_t hashRun(const SimConfig& config) {
  FleetSimulation sim(config, VehicleRig{});
  Fnv1a hash;
  do {
    for (const VehiclePeriod& period : sim.simulatePeriod({0, 1})) {
      for (const ImuSample& s : period.imu) {
        hash.add(s.stamp);
        hash.add(s.angular_velocity);
        hash.add(s.linear_acceleration);
      }
      for (const StampedPose& pose : [&period] {
             std::vector<StampedPose> poses;
             for (const GroundTruthOdom& odom : period.ground_truth) poses.push_back(odom.pose);
             return poses;
           }()) {
        hash.add(pose.stamp);
        hash.add(pose.position);
        hash.add(pose.orientation.coeffs().x());
        hash.add(pose.orientation.coeffs().w());
      }
      for (std::size_t h = 0; h < period.head_sweeps.size(); ++h) {
        const LidarSweep& sweep = period.head_sweeps[h];
        hash.add(sweep.stamp);
        hash.add(period.head_arrival[h]);
        for (const LidarPoint& p : sweep.points) {
          hash.add(p.x);
          hash.add(p.y);
          hash.add(p.z);
          hash.add(p.intensity);
          hash.add(p.ring);
          hash.add(p.time);
        }
        for (std::uint32_t id : sweep.object_ids) hash.add(id);
      }
    }
  } while (sim.advance());
  return hash.value();
}

// Recorded from the simulator with per-head sweeps before any realism source acted (the commit
// "Simulator: each head its own sweep").
constexpr std::uint64_t kIdealHash = 0xda73abbbea999ca5ULL;

TEST(RealismIdeal, ReproducesTheWorldBeforeTheRealismSources) {
  EXPECT_EQ(hashRun(smallDrive(RealismSources::ideal())), kIdealHash);
}

TEST(RealismIdeal, EachSensorSourceChangesTheOutput) {
  for (const char* source : {"calibration", "clocks", "lidar", "imu"}) {
    EXPECT_NE(hashRun(smallDrive(parseRealism(source))), kIdealHash) << source;
  }
}

TEST(RealismClocks, HeadStampsCarryTheirClockOffsetAndDrift) {
  FleetSimulation ideal(smallDrive(RealismSources::ideal()), VehicleRig{});
  FleetSimulation clocked(smallDrive(parseRealism("clocks")), VehicleRig{});
  int compared = 0;
  do {
    const std::vector<VehiclePeriod> a = ideal.simulatePeriod({0, 1});
    const std::vector<VehiclePeriod> b = clocked.simulatePeriod({0, 1});
    for (int v = 0; v < 2; ++v) {
      const VehicleClocks& clocks = clocked.sensorTruth(v).clocks;
      ASSERT_EQ(a[v].head_sweeps.size(), b[v].head_sweeps.size());
      for (std::size_t h = 0; h < a[v].head_sweeps.size(); ++h) {
        const StampNs t = a[v].head_sweeps[h].stamp;
        const double elapsed = toSeconds(t - ideal.config().start_stamp);
        const double expected = clocks.heads[h].offset_s + clocks.heads[h].drift * elapsed;
        EXPECT_NEAR(toSeconds(b[v].head_sweeps[h].stamp - t), expected, 2e-9);
        EXPECT_EQ(b[v].head_sweeps[h].points.size(), a[v].head_sweeps[h].points.size());
        ++compared;
      }
      ASSERT_EQ(a[v].imu.size(), b[v].imu.size());
      for (std::size_t k = 0; k < a[v].imu.size();
           ++k) {  // jitter moves the stamp, not the reading
        EXPECT_EQ(a[v].imu[k].angular_velocity, b[v].imu[k].angular_velocity);
        EXPECT_LT(std::abs(toSeconds(b[v].imu[k].stamp - a[v].imu[k].stamp)),
                  6.0 * clocks.imu_jitter_sigma_s);
      }
    }
    ideal.advance();
  } while (clocked.advance());
  EXPECT_GT(compared, 40);
  EXPECT_NE(clocked.sensorTruth(0).clocks.heads[0].offset_s, 0.0);
}

TEST(RealismCalibration, NominalAndTrueRigs) {
  FleetSimulation sim(smallDrive(parseRealism("calibration,imu")), VehicleRig{});
  const VehicleRig drawing;
  EXPECT_TRUE(sim.nominalRig().T_lidar_imu.isApprox(drawing.T_lidar_imu, 0.0));
  EXPECT_TRUE(sim.nominalRig().heads[1].T_lidar_head.isApprox(drawing.heads[1].T_lidar_head, 0.0));
  EXPECT_EQ(sim.nominalRig().imu.gyro_noise_density, adis16470Datasheet().gyro_noise_density);
  EXPECT_FALSE(sim.trueRig(0).T_lidar_imu.isApprox(drawing.T_lidar_imu, 1e-6));
  EXPECT_FALSE(sim.trueRig(0).T_lidar_imu.isApprox(sim.trueRig(1).T_lidar_imu, 1e-6));
  ASSERT_TRUE(sim.sensorTruth(0).imu.has_value());
  // Ground truth is the true IMU pose: the ideal run's (nominal mount) moved by the mount error.
  FleetSimulation ideal(smallDrive(RealismSources::ideal()), VehicleRig{});
  const GroundTruthOdom truth = sim.simulatePeriod({0}).front().ground_truth.back();
  const GroundTruthOdom nominal = ideal.simulatePeriod({0}).front().ground_truth.back();
  const Eigen::Isometry3d expected =
      nominal.pose.transform() * drawing.T_lidar_imu.inverse() * sim.trueRig(0).T_lidar_imu;
  EXPECT_LT((truth.pose.transform().translation() - expected.translation()).norm(), 1e-9);
  EXPECT_TRUE(truth.pose.transform().linear().isApprox(expected.linear(), 1e-9));
}

}  // namespace
}  // namespace duloc::sim
