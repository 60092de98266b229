// Cost of the motion module's hot paths: trajectory evaluation (called per LiDAR point), planning,
// IMU synthesis and traffic planning.
#include <benchmark/benchmark.h>

#include "duloc/sim/motion/imu_simulator.hpp"
#include "duloc/sim/motion/traffic.hpp"
#include "duloc/sim/motion/vehicle_trajectory.hpp"
#include "motion_test_scenes.hpp"

namespace duloc::sim {
namespace {

struct Scene {
  LaneGraph graph = testing::gridGraph(8, 6, 70.0);
  Terrain terrain = testing::portTerrain();
  VehicleRig rig;
};

const VehicleTrajectory& sharedTrajectory() {
  static const VehicleTrajectory trajectory = [] {
    const Scene scene;
    return planVehicleTrajectory(scene.graph, scene.terrain, scene.rig, MotionLimits{}, 600.0, 1,
                                 10);
  }();
  return trajectory;
}

void BM_TrajectoryAt(benchmark::State& state) {
  const VehicleTrajectory& traj = sharedTrajectory();
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(traj.at(t));
    t += 2.7e-6 * 1000.0;  // strides through the drive
    if (t > 600.0) t -= 600.0;
  }
}
BENCHMARK(BM_TrajectoryAt);

void BM_TrajectoryPoseAt(benchmark::State& state) {
  const VehicleTrajectory& traj = sharedTrajectory();
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(traj.poseAt(t));
    t += 2.7e-3;
    if (t > 600.0) t -= 600.0;
  }
}
BENCHMARK(BM_TrajectoryPoseAt);

void BM_Plan600s(benchmark::State& state) {
  const Scene scene;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(planVehicleTrajectory(scene.graph, scene.terrain, scene.rig,
                                                   MotionLimits{}, 600.0, seed++, 10));
  }
}
BENCHMARK(BM_Plan600s)->Unit(benchmark::kMillisecond);

void BM_Imu600s(benchmark::State& state) {
  const VehicleTrajectory& traj = sharedTrajectory();
  for (auto _ : state) {
    ImuSimulator sim(traj, VehicleRig{}, ImuSimulatorParams{}, 1, 0);
    benchmark::DoNotOptimize(sim.generateAll());
  }
}
BENCHMARK(BM_Imu600s)->Unit(benchmark::kMillisecond);

void BM_Traffic10Actors600s(benchmark::State& state) {
  const Scene scene;
  for (auto _ : state)
    benchmark::DoNotOptimize(planTraffic(scene.graph, scene.terrain, 10, 600.0, 3));
}
BENCHMARK(BM_Traffic10Actors600s)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace duloc::sim

BENCHMARK_MAIN();
