// Stages 1 and 2 of the fleet replay: the cached prior map of the world seed, the drive day.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <thread>

#include "replay_steps.hpp"

namespace duloc::replay {

namespace fs = std::filesystem;

process::ChildUsage runStep(const std::string& name, const std::vector<std::string>& argv,
                            const std::string& log, const std::atomic<bool>& stop) {
  process::ChildProcess child(name, argv, log);
  while (true) {
    if (const auto usage = child.waitFor(0.25)) {
      if (usage->exit_code != 0) {
        throw std::runtime_error(
            fmt::format("{} failed (exit {}); see {}", name, usage->exit_code, log));
      }
      return *usage;
    }
    if (stop) {
      child.stop(2.0);
      throw Interrupted();
    }
  }
}

fs::path cacheRoot(const FleetOptions& options) {
  if (!options.cache_dir.empty()) return options.cache_dir;
  const char* home = std::getenv("HOME");
  return fs::path(home != nullptr ? home : "/tmp") / ".cache" / "duloc-fleet";
}

namespace {

/// A realism list as a file name: "lidar,imu" -> "lidar+imu".
std::string cacheName(std::string realism) {
  for (char& c : realism) {
    if (c == ',') c = '+';
  }
  return realism;
}

/// The survey and map recipe: raised whenever duloc-sim's survey or duloc-mapbuild change what they
/// make, so a cache of an older recipe is built again rather than reused. 2: the map builder
/// self-calibrates the survey's head mounts.
constexpr int kMapRecipe = 2;

}  // namespace

fs::path prepareTiles(const FleetOptions& options, const Toolbox& tools, const Logger& logger,
                      const std::atomic<bool>& stop) {
  const fs::path done =
      cacheRoot(options) / fmt::format("{}_seed{}_{}_r{}", options.world, options.seed,
                                       cacheName(options.realism), kMapRecipe);
  if (fs::exists(done / "tiles" / "manifest.json")) {
    logger.info("prior map of {} seed {} ({} world): cached in {}", options.world, options.seed,
                options.realism, done.string());
    return done / "tiles";
  }
  const fs::path work = done.string() + fmt::format(".partial-{}", ::getpid());
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string log = (work / "build.log").string();
  const std::string seed = std::to_string(options.seed);
  logger.info("surveying {} seed {} ({} sweeps/s, at most {} s; log {})", options.world, seed,
              options.surveySweepRate(), options.surveyDuration(), log);
  runStep(
      "duloc-sim survey",
      {tools.program("duloc-sim"), "survey", "--world", options.world, "--seed", seed, "--realism",
       options.realism, "--sweep-rate", fmt::format("{}", options.surveySweepRate()), "--duration",
       fmt::format("{}", options.surveyDuration()), "--no-labels", "--out",
       (work / "survey").string(), "--log-level", "warn"},
      log, stop);
  logger.info("building the prior map");
  runStep("duloc-mapbuild",
          {tools.program("duloc-mapbuild"), "--survey", (work / "survey" / "survey").string(),
           "--out", (work / "map.pcd").string(), "--log-level", "warn"},
          log, stop);
  logger.info("tiling the prior map");
  runStep("duloc-tiler",
          {tools.program("duloc-tiler"), "--map", (work / "map.pcd").string(), "--tile-size", "50",
           "--out", (work / "tiles").string(), "--map-id",
           fmt::format("{}-{}", options.world, seed), "--log-level", "warn"},
          log, stop);
  fs::remove_all(work / "survey");
  fs::remove(work / "map.pcd");
  fs::create_directories(done.parent_path());
  fs::remove_all(done);
  fs::rename(work, done);  // atomic: a cache entry is whole or absent
  logger.info("prior map cached in {}", done.string());
  return done / "tiles";
}

namespace {

std::string joined(const std::vector<std::string>& argv) {
  std::string text;
  for (std::size_t i = 1; i < argv.size(); ++i) text += argv[i] + "\n";  // not the program's path
  return text;
}

/// A drive day recorded by the same simulator arguments, whole (every vehicle's ground truth).
bool sameDriveRecorded(const fs::path& sim, const std::string& arguments, int vehicles) {
  std::ifstream in(sim / "drive_arguments.txt");
  const std::string recorded((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  if (!in.good() && recorded.empty()) return false;
  if (recorded != arguments || !fs::exists(sim / "world.json")) return false;
  for (int v = 1; v <= vehicles; ++v) {
    if (!fs::exists(sim / vehicleName(v) / "ground_truth.tum")) return false;
  }
  return true;
}

}  // namespace

void recordDrive(const FleetOptions& options, const FaultPlan& plan, const Toolbox& tools,
                 const Logger& logger, const std::atomic<bool>& stop) {
  const fs::path sim = fs::path(options.out_dir) / "sim";
  std::vector<std::string> argv = {tools.program("duloc-sim"),
                                   "drive",
                                   "--world",
                                   options.world,
                                   "--seed",
                                   std::to_string(options.seed),
                                   "--realism",
                                   options.realism,
                                   "--day-seed",
                                   std::to_string(options.day_seed),
                                   "--vehicles",
                                   std::to_string(options.vehicles),
                                   "--duration",
                                   fmt::format("{}", options.duration_s),
                                   "--changed",
                                   fmt::format("{}", options.changed),
                                   "--dynamic",
                                   std::to_string(options.dynamic),
                                   "--no-labels",
                                   "--no-compress",
                                   "--out",
                                   sim.string(),
                                   "--log-level",
                                   "warn"};
  for (const std::string& a : plan.simulatorArguments()) argv.push_back(a);
  if (sameDriveRecorded(sim, joined(argv), options.vehicles)) {
    logger.info("drive day: reusing the recording in {} (same simulator arguments)", sim.string());
    return;
  }
  fs::remove_all(sim);
  // Drive bags are stored uncompressed: zstd saved only ~20 % of the float point data, and
  // decompressing it cost each replaying agent ~12 % of its CPU, which a vehicle reading its
  // LiDAR driver does not spend. A vehicle-second (two heads at 10 Hz, labels off) is ~8 MB.
  const double need_bytes = 8e6 * options.duration_s * options.vehicles;
  const auto space = fs::space(options.out_dir);
  if (static_cast<double>(space.available) < 1.2 * need_bytes) {
    throw std::runtime_error(
        fmt::format("the drive day needs ~{:.1f} GB of bags in {} but only {:.1f} GB are free; "
                    "choose a shorter --duration, fewer --vehicles or another --out",
                    need_bytes / 1e9, options.out_dir, static_cast<double>(space.available) / 1e9));
  }
  const std::string log = (fs::path(options.out_dir) / "logs" / "duloc-sim.log").string();
  logger.info("simulating the drive day: {} vehicles x {} s (log {})", options.vehicles,
              options.duration_s, log);
  const process::ChildUsage usage = runStep("duloc-sim drive", argv, log, stop);
  std::ofstream(sim / "drive_arguments.txt") << joined(argv);
  logger.info("drive day simulated in {:.0f} s of CPU", usage.cpu_s);
}

}  // namespace duloc::replay
