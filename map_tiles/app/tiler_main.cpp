// duloc-tiler: splits a PCD prior map into a versioned tile store, or verifies a store.
//   duloc-tiler --map map.pcd --tile-size 50 --out tiles/ [--map-id NAME] [--voxel 1.0]
//   duloc-tiler --verify tiles/
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "duloc/common/logger.hpp"
#include "duloc/map_tiles/tile_error.hpp"
#include "duloc/map_tiles/tile_store.hpp"
#include "duloc/map_tiles/tiler.hpp"
#include "pcd_reader.hpp"

namespace {

namespace fs = std::filesystem;
namespace mt = duloc::map_tiles;

struct Options {
  std::string map_path;
  std::string out_dir;
  std::string verify_dir;
  std::string map_id;  ///< empty: the existing store's, else the PCD file's stem
  std::string json_path;
  mt::TilerParams params;
  std::string log_level = "info";
};

// A PCD stem like "map-2026.12.13" is already a valid id; anything else is made into one.
std::string defaultMapId(const Options& options) {
  std::error_code ec;
  if (fs::exists(fs::path(options.out_dir) / mt::kManifestFileName, ec)) {
    return mt::TileStore::open(options.out_dir).manifest().map_id;
  }
  std::string id = fs::path(options.map_path).stem().string().substr(0, 63);
  for (char& c : id) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
    if (!ok) c = '_';
  }
  return id.empty() ? "map" : id;
}

// One line per tile on a terminal (overwritten), every tenth of the way otherwise.
mt::TilerProgress makeProgress() {
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  return [tty](std::size_t done, std::size_t total) {
    if (tty) {
      std::fprintf(stderr, "\rtiling: %zu/%zu tiles", done, total);
      if (done == total) std::fprintf(stderr, "\n");
    } else if (done == total || (total >= 10 && done % (total / 10) == 0)) {
      std::fprintf(stderr, "tiling: %zu/%zu tiles\n", done, total);
    }
  };
}

nlohmann::json reportJson(const mt::TilingReport& r, double read_s) {
  return {{"points_in", r.points_in},
          {"points_dropped", r.points_dropped},
          {"tiles_total", r.tiles_total},
          {"tiles_written", r.tiles_written},
          {"tiles_unchanged", r.tiles_unchanged},
          {"tiles_similar", r.tiles_similar},
          {"tiles_removed", r.tiles_removed},
          {"planes_total", r.planes_total},
          {"bytes_on_disk", r.bytes_on_disk},
          {"manifest_version", r.manifest_version},
          {"read_s", read_s},
          {"tiling_s", r.seconds},
          {"points_per_s", r.seconds > 0 ? static_cast<double>(r.points_in) / r.seconds : 0.0}};
}

int runTile(Options options, const duloc::Logger& logger) {
  options.params.map_id = options.map_id.empty() ? defaultMapId(options) : options.map_id;
  const auto start = std::chrono::steady_clock::now();
  std::vector<mt::TilePoint> points = mt::readPcdMap(options.map_path);
  const double read_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  logger.info("read {} points from {} in {:.2f} s", points.size(), options.map_path, read_s);
  // Moved in: the tiler reorders the map in place instead of holding a second copy.
  const mt::TilingReport report =
      mt::tileMap(std::move(points), options.out_dir, options.params, logger, makeProgress());
  const nlohmann::json json = reportJson(report, read_s);
  std::cout << json.dump(1) << "\n";
  if (!options.json_path.empty()) {
    std::FILE* f = std::fopen(options.json_path.c_str(), "w");
    if (f == nullptr) throw std::runtime_error(options.json_path + ": cannot write the report");
    std::fprintf(f, "%s\n", json.dump(1).c_str());
    std::fclose(f);
  }
  return 0;
}

int runVerify(const std::string& dir) {
  const mt::TileStore store = mt::TileStore::open(dir);
  const mt::VerifyReport report = store.verify();
  for (const mt::TileProblem& p : report.problems) {
    std::cout << "BAD " << p.tile << " [" << mt::toString(p.kind) << "] " << p.message << "\n";
  }
  for (const std::string& f : report.unlisted_files) std::cout << "unlisted " << f << "\n";
  std::cout << dir << ": map '" << store.manifest().map_id << "' manifest v"
            << store.manifest().manifest_version << ", " << report.tiles_checked
            << " tiles checked, " << report.problems.size() << " bad\n";
  return report.ok() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app{"duloc-tiler: split a PCD prior map into versioned, checksummed tiles"};
  app.add_option("--map", options.map_path, "prior map (PCD, map frame)")->check(CLI::ExistingFile);
  app.add_option("--out", options.out_dir, "tile store directory (created or updated)");
  app.add_option("--verify", options.verify_dir, "check every tile of this store and exit")
      ->check(CLI::ExistingDirectory);
  app.add_option("--tile-size", options.params.tile_size_m, "tile edge [m]")->capture_default_str();
  app.add_option("--voxel", options.params.planes.voxel_size_m, "plane voxel edge [m]")
      ->capture_default_str();
  app.add_option("--min-points", options.params.planes.min_points, "points per voxel for a plane")
      ->capture_default_str();
  app.add_option("--map-id", options.map_id,
                 "map id (default: the existing store's, else the PCD file name)");
  app.add_option("--zstd-level", options.params.encode.zstd_level, "1..19")->capture_default_str();
  app.add_option("--change", options.params.change_detection,
                 "when a listed tile counts as changed: exact (any point differs) or geometric "
                 "(voxel planes appeared, vanished or moved; for a map from a new survey)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, mt::ChangeDetection>{
              {"exact", mt::ChangeDetection::kContentHash},
              {"geometric", mt::ChangeDetection::kGeometric}},
          CLI::ignore_case))
      ->default_str("exact");
  app.add_option("--change-cluster", options.params.change.min_cluster_voxels,
                 "geometric: connected changed voxels that make a tile changed")
      ->capture_default_str();
  app.add_flag("!--keep-missing", options.params.remove_missing,
               "keep tiles the new map no longer covers");
  app.add_option("--json", options.json_path, "also write the tiling report to this file");
  app.add_option("--log-level", options.log_level, "debug, info, warn, error")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const duloc::Logger logger(duloc::makeStderrSink(), "duloc-tiler",
                               duloc::parseLogLevel(options.log_level));
    if (!options.verify_dir.empty()) return runVerify(options.verify_dir);
    if (options.map_path.empty() || options.out_dir.empty()) {
      std::cerr << "duloc-tiler: give --map and --out, or --verify (see --help)\n";
      return 2;
    }
    return runTile(options, logger);
  } catch (const std::exception& e) {
    std::cerr << "duloc-tiler: " << e.what() << "\n";
    return 2;
  }
}
