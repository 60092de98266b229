// Benchmarks of the simulated world (built, not run in CI): rays per second of a sweep in the
// yard and port worlds, instance update + commit, scene build and world generation.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "duloc/sim/world/lidar_simulator.hpp"
#include "duloc/sim/world/structure_shapes.hpp"
#include "duloc/sim/world/world_generator.hpp"

namespace duloc::sim {
namespace {

Eigen::Isometry3d poseAt(double x, double y, double z, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

/// A vehicle driving at 8 m/s and turning at 0.2 rad/s from the lane node nearest the blocks'
/// middle.
PoseAtTime drivingInTheYard(const World& world, const VehicleRig& rig) {
  Eigen::AlignedBox2d yard;
  for (const ContainerBlock& block : world.blocks) yard.extend(block.footprint);
  Eigen::Vector2d start = world.lanes.nodes.front();
  for (const Eigen::Vector2d& node : world.lanes.nodes) {
    if ((node - yard.center()).norm() < (start - yard.center()).norm()) start = node;
  }
  const Terrain terrain = world.terrain;
  const double lift = rig.body.lidar_height;
  return [start, terrain, lift](double t) {
    const double x = start.x() + 8.0 * t;
    return poseAt(x, start.y(), terrain.height(x, start.y()) + lift, 0.2 * t);
  };
}

void sweepBenchmark(benchmark::State& state, WorldPreset preset) {
  const World world = generateWorld(preset, 1);
  const PortScene scene(world);
  const VehicleRig rig;
  LidarSimulator lidar(scene, rig);
  const PoseAtTime pose = drivingInTheYard(world, rig);
  std::size_t points = 0;
  StampNs stamp = 0;
  double t = 0.0;
  for (auto _ : state) {
    const std::vector<LidarSweep> sweeps = lidar.scan(stamp, t, pose);
    points = 0;
    for (const LidarSweep& sweep : sweeps) {
      points += sweep.points.size();
      benchmark::DoNotOptimize(sweep.points.data());
    }
    stamp += 100'000'000;
    t += 0.1;
    if (t > 2.0) t = 0.0;  // stay near the start node
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(lidar.raysPerSweep()));
  state.counters["rays_per_sweep"] = static_cast<double>(lidar.raysPerSweep());
  state.counters["points_per_sweep"] = static_cast<double>(points);
  state.counters["static_triangles"] = static_cast<double>(scene.staticTriangleCount());
}

void BM_YardSweep(benchmark::State& state) { sweepBenchmark(state, WorldPreset::kYard); }
void BM_PortSweep(benchmark::State& state) { sweepBenchmark(state, WorldPreset::kPort); }

void BM_InstanceUpdateCommit(benchmark::State& state) {
  const World world = generateWorld(WorldPreset::kYard, 1);
  PortScene scene(world);
  const VehicleRig rig;
  const PrototypeId igv = scene.registerPrototype(igvShapes(rig.body), ObjectKind::kIgv);
  const PrototypeId truck = scene.registerPrototype(truckShapes(), ObjectKind::kTruck);
  const auto count = static_cast<int>(state.range(0));
  std::vector<InstanceId> instances;
  for (int i = 0; i < count; ++i) {
    instances.push_back(scene.createInstance(i % 2 == 0 ? igv : truck,
                                             world.next_object_id + static_cast<std::uint32_t>(i),
                                             poseAt(20.0 + 5.0 * i, 47.0, 1.0, 0.0)));
  }
  double t = 0.0;
  for (auto _ : state) {
    t += 0.1;
    for (int i = 0; i < count; ++i) {
      scene.setPose(instances[static_cast<std::size_t>(i)],
                    poseAt(20.0 + 5.0 * i + t, 47.0 + std::sin(t + i), 1.0, 0.01 * t));
    }
    scene.commit();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * count);
}

void BM_BuildScene(benchmark::State& state, WorldPreset preset) {
  const World world = generateWorld(preset, 1);
  for (auto _ : state) {
    const PortScene scene(world);
    benchmark::DoNotOptimize(scene.staticTriangleCount());
  }
}

void BM_GenerateWorld(benchmark::State& state, WorldPreset preset) {
  for (auto _ : state) {
    const World world = generateWorld(preset, 1);
    benchmark::DoNotOptimize(world.objects.data());
  }
}

BENCHMARK(BM_YardSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PortSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InstanceUpdateCommit)->Arg(10)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BuildScene, yard, WorldPreset::kYard)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildScene, port, WorldPreset::kPort)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK_CAPTURE(BM_GenerateWorld, port, WorldPreset::kPort)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace duloc::sim

BENCHMARK_MAIN();
