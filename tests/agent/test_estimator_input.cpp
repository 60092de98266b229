// The estimator on a live simulated drive with damaged input: duplicated and out-of-order IMU
// samples, NaN points, empty sweeps. It counts what it dropped, never stops, keeps the 100 Hz pose
// flowing and stays on the ground truth (lio mode: no prior map needed).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "duloc/localization/fusing_sensor_source.hpp"
#include "duloc/localization/localization_run.hpp"
#include "duloc/sim/nominal_calibration.hpp"
#include "duloc/sim/sim_sensor_source.hpp"

namespace duloc::localization {
namespace {

TEST(EstimatorInput, SurvivesDamagedInputAndStaysOnTrack) {
  sim::SimConfig config;
  config.world = "yard";
  config.seed = 8;
  config.duration_s = 12.0;
  config.dynamic_objects = 3;
  config.out_dir = "unused";
  // Ideal sensors: this test is about damaged input; its 0.3 m drift bound is the ideal world's.
  config.realism = sim::RealismSources::ideal();
  auto simulation = std::make_shared<sim::FleetSimulation>(config, sim::VehicleRig{});
  sim::SimSensorSource heads(simulation, 0, true);
  // Each head's own sweep, fused with the nominal calibration as every agent path does.
  FusingSensorSource source(heads, sim::nominalCalibration(simulation->nominalRig(), "IGV01"));

  RunOptions options;
  options.estimator.mode = core::MatchMode::kLio;
  LocalizationRun run(options, nullptr);
  std::vector<StampedPose> truth;
  std::size_t imu_seen = 0;
  std::size_t sweeps_seen = 0;
  std::optional<ImuSample> held;  // to swap two samples: out of order
  while (auto frame = source.next()) {
    if (auto* odom = std::get_if<GroundTruthOdom>(&*frame)) {
      if (truth
              .empty()) {  // start from the true pose: this test is about input, not initialisation
        InitialPose start;
        start.pose = odom->pose;
        run.process(SensorFrame(start));
      }
      truth.push_back(odom->pose);
      continue;
    }
    if (std::holds_alternative<InitialPose>(*frame)) continue;
    if (auto* imu = std::get_if<ImuSample>(&*frame)) {
      ++imu_seen;
      if (imu_seen % 50 == 0) run.process(*frame);  // a duplicate
      if (imu_seen % 97 == 0) {
        held = *imu;  // delivered after its successor
        continue;
      }
      run.process(*frame);
      if (held) {
        run.process(SensorFrame(*held));
        held.reset();
      }
      continue;
    }
    auto& sweep = std::get<LidarSweep>(*frame);
    ++sweeps_seen;
    if (sweeps_seen % 20 == 0) sweep.points.clear();  // an empty sweep
    for (std::size_t i = 0; i < sweep.points.size(); i += 100)
      sweep.points[i].x = std::numeric_limits<float>::quiet_NaN();
    run.process(*frame);
  }
  const auto& counters = run.estimator().counters();
  EXPECT_GE(counters.imu_duplicate, imu_seen / 50 - 1);
  EXPECT_GE(counters.imu_out_of_order + counters.imu_late_used, imu_seen / 97 - 1);
  EXPECT_GT(run.summary().non_finite_points, 0u);
  EXPECT_GE(run.summary().empty_sweeps, sweeps_seen / 20 - 1);
  // 100 Hz from the first sweep to the end.
  EXPECT_GE(run.summary().poses.size(), 1150u);
  const Trajectory ground_truth(truth);
  double worst = 0.0;
  for (const StampedPose& pose : run.summary().poses) {
    if (const auto gt = ground_truth.interpolate(pose.stamp, 30'000'000))
      worst = std::max(worst, (gt->position - pose.position).norm());
  }
  EXPECT_LT(worst, 0.3) << "lio drifted more than 0.3 m in 12 s";
  // Every IMU sample the run was given is timed; the cost per period adds them to the sweeps'.
  EXPECT_EQ(run.summary().imu_samples, imu_seen + imu_seen / 50);  // with the duplicates
  EXPECT_GT(run.summary().imu_ms_total, 0.0);
  double sweeps_ms = 0.0;
  for (const double ms : run.summary().sweep_cpu_ms) sweeps_ms += ms;
  const auto sweeps = static_cast<double>(run.summary().sweep_cpu_ms.size());
  EXPECT_DOUBLE_EQ(estimatorMsPerPeriod(run.summary()),
                   (sweeps_ms + run.summary().imu_ms_total) / sweeps);
  EXPECT_EQ(estimatorMsPerPeriod(RunSummary{}), 0.0);
}

}  // namespace
}  // namespace duloc::localization
