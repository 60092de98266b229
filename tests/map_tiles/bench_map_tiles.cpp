// bench_map_tiles: not a test; run by hand for docs/BENCHMARKS.md. Tiler throughput (points/s,
// whole pipeline incl. plane fits and atomic writes), plane fitting alone, and encode/decode of
// a tile whose file is ~1 MB (a 50 m tile of a moderately dense map).
#include <benchmark/benchmark.h>

#include "duloc/map_tiles/tile_codec.hpp"
#include "duloc/map_tiles/tile_store.hpp"
#include "duloc/map_tiles/tiler.hpp"
#include "tiles_test_support.hpp"

namespace duloc::map_tiles {
namespace {

// Ground at `density` points/m^2 plus, every 10 m, a 3 m high wall: roughly a yard map.
std::vector<TilePoint> yardLikeMap(double extent_m, double density, std::uint32_t seed) {
  std::vector<TilePoint> points = test::groundMap(0.0, extent_m, 0.0, extent_m, density, seed);
  for (double x = 5.0; x < extent_m; x += 10.0) {
    const auto wall = test::planePoints({x, 0.5 * extent_m, 1.5}, {1.0, 0.0, 0.0}, 3.0, 0.01,
                                        static_cast<int>(3.0 * extent_m * density / 4.0), seed);
    for (TilePoint p : wall) {
      p.y = static_cast<float>(std::fmod(std::abs(p.y) * 97.0, extent_m));
      points.push_back(p);
    }
  }
  return points;
}

// A tile whose encoded file is close to 1 MB.
Tile oneMegabyteTile() {
  int count = 60000;
  for (int i = 0; i < 3; ++i) {
    Tile tile = test::sampleTile({0, 0}, count, 1);
    const double size = static_cast<double>(encodeTile(tile).size());
    count = static_cast<int>(count * static_cast<double>(1 << 20) / size);
  }
  return test::sampleTile({0, 0}, count, 1);
}

void BM_TileMap(benchmark::State& state) {
  const auto points = yardLikeMap(static_cast<double>(state.range(0)), 20.0, 3);
  test::TempDir temp;
  TilerParams params;
  params.map_id = "bench";
  std::uint64_t bytes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(temp.path() / "tiles");
    state.ResumeTiming();
    bytes = tileMap(points, temp.sub("tiles"), params).bytes_on_disk;
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(points.size()));
  state.counters["points"] = static_cast<double>(points.size());
  state.counters["disk_mb"] = static_cast<double>(bytes) / (1 << 20);
  state.counters["bytes_per_point"] =
      static_cast<double>(bytes) / static_cast<double>(points.size());
}
// Wall time: the atomic writes' fsyncs are part of what a tiling run costs.
BENCHMARK(BM_TileMap)->Arg(100)->Arg(300)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_FitVoxelPlanes(benchmark::State& state) {
  const auto points = yardLikeMap(50.0, 20.0, 4);
  for (auto _ : state) benchmark::DoNotOptimize(fitVoxelPlanes(points, PlaneFitParams{}));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(points.size()));
}
BENCHMARK(BM_FitVoxelPlanes)->Unit(benchmark::kMillisecond);

void BM_EncodeTile1MB(benchmark::State& state) {
  Tile tile = oneMegabyteTile();
  EncodeOptions options;
  options.zstd_level = static_cast<int>(state.range(0));
  std::size_t size = 0;
  for (auto _ : state) size = encodeTile(tile, options).size();
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(size));
  state.counters["file_mb"] = static_cast<double>(size) / (1 << 20);
  state.counters["raw_mb"] = static_cast<double>(tile.header.raw_bytes) / (1 << 20);
  state.counters["points"] = static_cast<double>(tile.points.size());
  state.counters["planes"] = static_cast<double>(tile.planes.size());
}
BENCHMARK(BM_EncodeTile1MB)->Arg(1)->Arg(3)->Arg(9)->Unit(benchmark::kMillisecond);

void BM_DecodeTile1MB(benchmark::State& state) {
  Tile tile = oneMegabyteTile();
  const std::vector<std::uint8_t> bytes = encodeTile(tile);
  TileExpectation expect;
  expect.map_id = tile.header.map_id;
  expect.id = tile.header.id;
  expect.tile_version = tile.header.tile_version;
  if (state.range(0) != 0) expect.file_sha256 = sha256(bytes.data(), bytes.size());
  for (auto _ : state) benchmark::DoNotOptimize(decodeTile(bytes, expect));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
  state.counters["file_mb"] = static_cast<double>(bytes.size()) / (1 << 20);
}
BENCHMARK(BM_DecodeTile1MB)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace duloc::map_tiles

BENCHMARK_MAIN();
