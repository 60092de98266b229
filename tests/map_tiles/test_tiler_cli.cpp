// duloc-tiler run as a process: a PCD map becomes a verified store; corrupted tiles make
// --verify exit non-zero naming each of them; re-tiling a changed map bumps only its tiles.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "duloc/common/run_command.hpp"
#include "duloc/map_tiles/tile_store.hpp"
#include "tiles_test_support.hpp"

#ifndef DULOC_TILER_EXE
#error "DULOC_TILER_EXE must name the duloc-tiler executable"
#endif

namespace duloc::map_tiles {
namespace {

using test::TempDir;

using ProcessResult = process::CommandResult;  ///< `out`: its report (stderr: logs and progress)

ProcessResult runTiler(std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), DULOC_TILER_EXE);
  return process::runCommand(arguments);
}

TEST(DulocTiler, TilesAPcdMapAndVerifiesIt) {
  TempDir temp;
  const std::vector<TilePoint> points = test::groundMap(-40.0, 60.0, -20.0, 30.0, 3.0, 1);
  test::writePcd(temp.sub("map.pcd"), points);
  const ProcessResult r = runTiler({"--map", temp.sub("map.pcd"), "--out", temp.sub("tiles"),
                                    "--tile-size", "50", "--map-id", "yard", "--voxel", "1.0"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report.at("points_in").get<std::size_t>(), points.size());
  EXPECT_EQ(report.at("tiles_total").get<int>(), 6);  // x: [-50, 0), [0, 50), [50, 100); y: 2 rows
  EXPECT_GT(report.at("points_per_s").get<double>(), 0.0);
  const TileStore store = TileStore::open(temp.sub("tiles"));
  EXPECT_EQ(store.manifest().map_id, "yard");
  std::size_t total = 0;
  for (const ManifestEntry& e : store.manifest().tiles) total += store.readTile(e.id).points.size();
  EXPECT_EQ(total, points.size());

  const ProcessResult v = runTiler({"--verify", temp.sub("tiles")});
  EXPECT_EQ(v.exit_code, 0) << v.out;
  EXPECT_NE(v.out.find("0 bad"), std::string::npos) << v.out;
}

TEST(DulocTiler, ReadsAsciiPcdWithOtherFieldsAndNoIntensity) {
  TempDir temp;
  {
    std::ofstream out(temp.sub("ascii.pcd"));
    out << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 8 4\nTYPE F F F U\n"
        << "COUNT 1 1 1 1\nWIDTH 400\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 400\n"
        << "DATA ascii\n";
    for (int i = 0; i < 400; ++i) {
      out << 0.25 * (i % 20) << " " << -0.25 * (i / 20) - 0.1 << " " << 0.001 * i << " 255\n";
    }
  }
  const ProcessResult r =
      runTiler({"--map", temp.sub("ascii.pcd"), "--out", temp.sub("tiles"), "--tile-size", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const TileStore store = TileStore::open(temp.sub("tiles"));
  EXPECT_EQ(store.manifest().map_id, "ascii");  // from the file name
  std::size_t total = 0;
  for (const ManifestEntry& e : store.manifest().tiles) {
    const Tile t = store.readTile(e.id);
    for (const TilePoint& p : t.points) {
      ASSERT_EQ(p.intensity, 0.0f);
      ASSERT_LE(p.x, 4.75f);
      ASSERT_LE(p.z, 0.4f);  // a double z field read as a value, not as raw bytes
    }
    total += t.points.size();
  }
  EXPECT_EQ(total, 400u);
}

TEST(DulocTiler, VerifyExitsNonZeroNamingEachBadTile) {
  TempDir temp;
  test::writePcd(temp.sub("map.pcd"), test::groundMap(0.0, 150.0, 0.0, 50.0, 1.0, 2));
  ASSERT_EQ(runTiler({"--map", temp.sub("map.pcd"), "--out", temp.sub("tiles")}).exit_code, 0);
  const TileStore store = TileStore::open(temp.sub("tiles"));
  ASSERT_EQ(store.manifest().tiles.size(), 3u);
  const ManifestEntry& a = store.manifest().tiles[0];
  const ManifestEntry& c = store.manifest().tiles[2];
  auto bytes = test::readAll(store.pathOf(a));
  bytes[300] ^= 1;
  test::writeAll(store.pathOf(a), bytes);
  bytes = test::readAll(store.pathOf(c));
  bytes.resize(200);
  test::writeAll(store.pathOf(c), bytes);

  const ProcessResult v = runTiler({"--verify", temp.sub("tiles")});
  EXPECT_EQ(v.exit_code, 1) << v.out;
  EXPECT_NE(v.out.find("BAD " + a.name), std::string::npos) << v.out;
  EXPECT_NE(v.out.find("BAD " + c.name), std::string::npos) << v.out;
  EXPECT_EQ(v.out.find("BAD " + store.manifest().tiles[1].name), std::string::npos) << v.out;
  EXPECT_NE(v.out.find("2 bad"), std::string::npos) << v.out;
}

TEST(DulocTiler, RetilingAChangedMapBumpsOnlyItsTiles) {
  TempDir temp;
  std::vector<TilePoint> points = test::groundMap(0.0, 100.0, 0.0, 50.0, 1.0, 3);
  test::writePcd(temp.sub("day1.pcd"), points);
  ASSERT_EQ(
      runTiler({"--map", temp.sub("day1.pcd"), "--out", temp.sub("tiles"), "--map-id", "yard"})
          .exit_code,
      0);
  for (int i = 0; i < 50; ++i)
    points.push_back({70.0f, 20.0f + 0.1f * static_cast<float>(i), 3.0f, 0.0f});
  test::writePcd(temp.sub("day2.pcd"), points);
  const ProcessResult r = runTiler({"--map", temp.sub("day2.pcd"), "--out", temp.sub("tiles")});
  ASSERT_EQ(r.exit_code, 0) << r.out;  // map id taken from the existing store
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report.at("tiles_written").get<int>(), 1);
  EXPECT_EQ(report.at("tiles_unchanged").get<int>(), 1);
  const Manifest m = TileStore::open(temp.sub("tiles")).manifest();
  EXPECT_EQ(m.manifest_version, 2u);
  EXPECT_EQ(m.find(TileId{0, 0})->version, 1u);
  EXPECT_EQ(m.find(TileId{1, 0})->version, 2u);
}

TEST(DulocTiler, BadInputGivesAnErrorNotACrash) {
  TempDir temp;
  test::writeAll(temp.path() / "junk.pcd", {'n', 'o', 't', ' ', 'p', 'c', 'd'});
  EXPECT_EQ(runTiler({"--map", temp.sub("junk.pcd"), "--out", temp.sub("tiles")}).exit_code, 2);
  EXPECT_NE(runTiler({"--map", temp.sub("missing.pcd"), "--out", temp.sub("t")}).exit_code, 0);
  test::writePcd(temp.sub("cut.pcd"), test::groundMap(0.0, 10.0, 0.0, 10.0, 5.0, 4));
  std::filesystem::resize_file(temp.path() / "cut.pcd",
                               std::filesystem::file_size(temp.path() / "cut.pcd") - 100);
  EXPECT_EQ(runTiler({"--map", temp.sub("cut.pcd"), "--out", temp.sub("tiles")}).exit_code, 2);
  test::writePcd(temp.sub("none.pcd"), {});
  EXPECT_EQ(runTiler({"--map", temp.sub("none.pcd"), "--out", temp.sub("tiles")}).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(temp.path() / "tiles" / kManifestFileName));
  EXPECT_EQ(runTiler({}).exit_code, 2);
  std::filesystem::create_directories(temp.path() / "empty");
  EXPECT_EQ(runTiler({"--verify", temp.sub("empty")}).exit_code, 2);  // no manifest
}

}  // namespace
}  // namespace duloc::map_tiles
