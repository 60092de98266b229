// A writer killed (SIGKILL) at random moments while it re-tiles a store over and over: whatever
// the moment, the store it leaves opens, its manifest names only intact tiles, and the next
// tiling run succeeds and sweeps the leftovers.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "duloc/common/child_process.hpp"
#include "duloc/map_tiles/tile_store.hpp"
#include "duloc/map_tiles/tiler.hpp"
#include "tiles_test_support.hpp"

namespace duloc::map_tiles {
namespace {

TilerParams params() {
  TilerParams p;
  p.map_id = "yard";
  p.tile_size_m = 25.0;
  return p;
}

// Runs in the forked child until killed: each round changes every tile's content.
[[noreturn]] void retileForever(const std::string& dir) {
  for (std::uint32_t round = 1;; ++round) {
    try {
      tileMap(test::groundMap(0.0, 100.0, 0.0, 100.0, 10.0, round), dir, params());
    } catch (...) {
      ::_exit(3);
    }
  }
}

TEST(StoreCrash, AKilledWriterNeverLeavesATornStore) {
  test::TempDir temp;
  const std::string dir = temp.sub("tiles");
  tileMap(test::groundMap(0.0, 100.0, 0.0, 100.0, 10.0, 0), dir, params());
  std::uint64_t last_version = 1;
  for (const int delay_ms : {15, 60, 130, 240, 410, 700, 1100, 1600}) {
    process::ChildOptions options;
    options.die_with_parent = true;
    process::ChildProcess writer(
        "writer", [&]() -> int { retileForever(dir); }, options);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    writer.signal(SIGKILL);
    ASSERT_EQ(writer.waitForExit(10.0), 128 + SIGKILL) << "the writer stopped on its own";

    const TileStore store = TileStore::open(dir);
    const VerifyReport report = store.verify();
    EXPECT_TRUE(report.ok()) << delay_ms << " ms: " << report.problems.front().message;
    EXPECT_EQ(store.manifest().tiles.size(), 16u);
    EXPECT_GE(store.manifest().manifest_version, last_version);
    last_version = store.manifest().manifest_version;
  }
  // The lock died with the writer; a new run sweeps temp and stale files.
  const TilingReport r = tileMap(test::groundMap(0.0, 100.0, 0.0, 100.0, 10.0, 999), dir, params());
  EXPECT_EQ(r.tiles_written, 16u);
  const VerifyReport after = TileStore::open(dir).verify();
  EXPECT_TRUE(after.ok());
  for (const std::string& f : after.unlisted_files) {  // only the previous generation is left
    EXPECT_NE(f.front(), '.') << f;
    EXPECT_NE(f.find(".tile"), std::string::npos) << f;
  }
  EXPECT_LE(after.unlisted_files.size(), 16u);
  EXPECT_GT(last_version, 1u) << "no kill landed after a commit: the test proved little";
}

}  // namespace
}  // namespace duloc::map_tiles
