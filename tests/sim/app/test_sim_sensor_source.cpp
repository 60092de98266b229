// SimSensorSource: the frames a live agent gets from the simulator, in arrival order.
#include <gtest/gtest.h>

#include "duloc/sim/sim_sensor_source.hpp"

namespace duloc::sim {
namespace {

TEST(SimSensorSource, DeliversFramesInArrivalOrder) {
  SimConfig config;
  config.world = "yard";
  config.seed = 4;
  config.duration_s = 2.0;
  config.out_dir = "unused";
  // Ideal clocks: the arrival bound below compares IMU stamps with sweep stamps on one clock; with
  // `clocks` on each head stamps in its own clock, a few ms off.
  config.realism = RealismSources::ideal();
  auto sim = std::make_shared<FleetSimulation>(config, VehicleRig{});
  SimSensorSource source(sim, 0);
  auto first = source.next();
  ASSERT_TRUE(first.has_value());
  ASSERT_TRUE(std::holds_alternative<InitialPose>(*first));
  std::size_t imu = 0;
  std::size_t sweeps = 0;
  StampNs last_imu = 0;
  while (auto frame = source.next()) {
    EXPECT_FALSE(std::holds_alternative<GroundTruthOdom>(*frame))
        << "ground truth leaked to the agent";
    if (const auto* sample = std::get_if<ImuSample>(&*frame)) {
      EXPECT_GT(sample->stamp, last_imu);
      last_imu = sample->stamp;
      ++imu;
    } else if (const auto* sweep = std::get_if<LidarSweep>(&*frame)) {
      // Each head's sweep arrives once complete: the IMU has reached its end (its stamp + 0.1 s -
      // one period), in that head's own frame.
      EXPECT_GE(last_imu, sweep->stamp + 90'000'000);
      EXPECT_FALSE(sweep->points.empty());
      EXPECT_TRUE(sweep->frame_id == "lidar_front_left" || sweep->frame_id == "lidar_rear_right")
          << sweep->frame_id;
      ++sweeps;
    }
  }
  EXPECT_EQ(sweeps, 40u) << "20 periods, two heads";
  EXPECT_NEAR(static_cast<double>(imu), 200.0, 1.0);
}

TEST(SimSensorSource, GroundTruthOnlyWhenAsked) {
  SimConfig config;
  config.world = "yard";
  config.duration_s = 0.5;
  config.out_dir = "unused";
  SimSensorSource source(std::make_shared<FleetSimulation>(config, VehicleRig{}), 0, true);
  std::size_t ground_truth = 0;
  while (auto frame = source.next())
    ground_truth += std::holds_alternative<GroundTruthOdom>(*frame) ? 1 : 0;
  EXPECT_EQ(ground_truth, 25u);
  EXPECT_THROW(SimSensorSource(std::make_shared<FleetSimulation>(config, VehicleRig{}), 3),
               std::out_of_range);
}

}  // namespace
}  // namespace duloc::sim
