// The agent's replay path: BagSensorSource over an uncompressed vehicle bag of 38 400-point
// sweeps at 10 Hz and IMU samples at 200 Hz, read and decoded into sensor frames (opening and
// closing the bag are not timed). Built with
// DULOC_BUILD_BENCHMARKS, not run in CI.
// Run: build/bin/bench_bag_replay --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>

#include "duloc/bag/bag_sensor_source.hpp"
#include "duloc/bag/bag_writer.hpp"
#include "duloc/bag/message_definitions.hpp"
#include "duloc/bag/ros_codecs.hpp"
#include "duloc/bag/vehicle_topics.hpp"

namespace {

namespace fs = std::filesystem;
namespace bag = duloc::bag;

constexpr std::size_t kRings = 32;
constexpr std::size_t kColumns = 1200;  // 38 400 points per sweep
constexpr int kSweeps = 50;             // 5 s at 10 Hz
constexpr int kImuPerSweep = 20;        // 200 Hz
constexpr duloc::StampNs kSweepPeriodNs = 100'000'000;

/// A ring scan of a 20 m cylinder with a few hundred missing (NaN) returns, as a sensor
/// reports them.
duloc::LidarSweep ringScan(duloc::StampNs stamp) {
  duloc::LidarSweep sweep;
  sweep.stamp = stamp;
  sweep.points.reserve(kRings * kColumns);
  for (std::size_t column = 0; column < kColumns; ++column) {
    const float azimuth = 6.2831853F * static_cast<float>(column) / kColumns;
    for (std::size_t ring = 0; ring < kRings; ++ring) {
      duloc::LidarPoint p;
      p.x = 20.0F * std::cos(azimuth);
      p.y = 20.0F * std::sin(azimuth);
      p.z = -2.0F + 0.125F * static_cast<float>(ring);
      if ((column * kRings + ring) % 97 == 0) p.x = std::nanf("");
      p.intensity = static_cast<float>((column + ring) % 256);
      p.ring = static_cast<std::uint16_t>(ring);
      p.time = 0.1F * static_cast<float>(column) / kColumns;
      sweep.points.push_back(p);
    }
  }
  return sweep;
}

void writeBag(const std::string& dir) {
  fs::remove_all(dir);
  bag::BagWriter writer(dir);
  const int lidar =
      writer.addTopic(bag::standardTopicInfo(bag::kLidarTopic, bag::kPointCloud2Type));
  const int imu = writer.addTopic(bag::standardTopicInfo(bag::kImuTopic, bag::kImuType));
  duloc::ImuSample sample;
  sample.linear_acceleration = Eigen::Vector3d(0.0, 0.0, 9.81);
  for (int i = 0; i < kSweeps; ++i) {
    const duloc::StampNs stamp = 1'700'000'000'000'000'000LL + i * kSweepPeriodNs;
    writer.write(lidar, stamp, bag::encodeLidarSweep(ringScan(stamp)));
    for (int k = 0; k < kImuPerSweep; ++k) {
      sample.stamp = stamp + k * (kSweepPeriodNs / kImuPerSweep);
      writer.write(imu, sample.stamp, bag::encodeImu(sample));
    }
  }
}

void BM_ReplayVehicleBag(benchmark::State& state) {
  const std::string dir =
      (fs::temp_directory_path() / ("duloc_bench_replay_" + std::to_string(::getpid()))).string();
  writeBag(dir);
  std::size_t sweeps = 0;
  std::size_t points = 0;
  for (auto _ : state) {
    state.PauseTiming();  // opening counts the messages once per bag: not a per-sweep cost
    auto source = std::make_unique<bag::BagSensorSource>(dir);
    state.ResumeTiming();
    while (auto frame = source->next()) {
      if (const auto* sweep = std::get_if<duloc::LidarSweep>(&*frame)) {
        ++sweeps;
        points += sweep->points.size();
      }
    }
    state.PauseTiming();
    source.reset();
    state.ResumeTiming();
  }
  fs::remove_all(dir);
  state.counters["sweeps_per_s"] =
      benchmark::Counter(static_cast<double>(sweeps), benchmark::Counter::kIsRate);
  state.counters["cpu_per_sweep"] = benchmark::Counter(
      static_cast<double>(sweeps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["points_per_sweep"] =
      static_cast<double>(points) / static_cast<double>(sweeps > 0 ? sweeps : 1);
}

BENCHMARK(BM_ReplayVehicleBag)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
