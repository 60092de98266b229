// duloc-agent (offline): localizes one vehicle from a rosbag2 bag against a prior-map tile store
// and writes the 100 Hz T_map_imu trajectory (TUM), run statistics and the per-pose health.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "duloc/agent/fusing_sensor_source.hpp"
#include "duloc/agent/localization_run.hpp"
#include "duloc/agent/prior_map_tiles.hpp"
#include "duloc/bag/bag_sensor_source.hpp"
#include "duloc/common/logger.hpp"
#include "duloc/common/statistics.hpp"
#include "duloc/common/tum.hpp"
#include "duloc/config/apply_calibration.hpp"
#include "duloc/config/estimator_config.hpp"
#include "duloc/map_service/dds_qos.hpp"
#include "agent_files.hpp"
#include "evidence_csv.hpp"
#include "health_csv.hpp"
#include "live_agent.hpp"
#include "run_stats_json.hpp"

namespace {

using duloc::percentile;

struct Options {
  std::string bag;
  std::string tiles;
  std::string mode;              ///< empty: estimator.yaml's (default dual)
  std::string config;            ///< vehicle.yaml; empty: <bag>/vehicle.yaml
  std::string estimator_config;  ///< estimator.yaml; empty: the built-in defaults
  std::string out;
  std::string stats;
  std::string initial_pose;
  std::string log_level = "info";
  std::string evidence_out;
  std::string health_out;
  /// [m] grid of the map-change evidence; the command line's overrides estimator.yaml's
  std::optional<double> evidence_cell_m;
  /// points per thinned sweep (the estimator's soft budget; 0: none); overrides estimator.yaml's
  std::optional<std::size_t> point_budget;
};

/// "x,y,z,yaw" (m, m, m, deg) -> a start pose with the default 0.5 m / 2 deg uncertainty.
duloc::InitialPose parseInitialPose(const std::string& text) {
  std::stringstream in(text);
  double v[4];
  char comma = 0;
  in >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3];
  if (!in) throw std::invalid_argument("--initial-pose '" + text + "' must be x,y,z,yaw (m, m, m, deg)");
  duloc::InitialPose pose;
  pose.pose.position = Eigen::Vector3d(v[0], v[1], v[2]);
  pose.pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(v[3] * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  return pose;
}

/// estimator.yaml (or the defaults), the vehicle's calibration, then the command line's flags.
duloc::core::EstimatorParams estimatorParams(const Options& options, const duloc::VehicleCalibration& calibration,
                                             const duloc::Logger& logger) {
  duloc::core::EstimatorParams params = duloc::agent_app::readEstimatorFile(options.estimator_config, logger);
  duloc::config::applyCalibration(params, calibration);
  if (!options.mode.empty()) params.mode = duloc::config::parseMatchMode(options.mode);
  if (options.evidence_cell_m) params.evidence_cell = *options.evidence_cell_m;
  if (options.point_budget) params.preprocess.max_points = *options.point_budget;
  params.validate();
  return params;
}

int run(const Options& options) {
  const duloc::Logger logger(duloc::makeStderrSink(), "duloc-agent", duloc::parseLogLevel(options.log_level));
  // What the user knows about the vehicle, beside the source of its frames.
  const duloc::VehicleCalibration calibration =
      duloc::agent_app::readCalibrationFile(options.config, options.bag, logger);
  duloc::agent::RunOptions run_options;
  run_options.estimator = estimatorParams(options, calibration, logger);
  const std::string mode = duloc::config::matchModeName(run_options.estimator.mode);
  if (!options.initial_pose.empty()) run_options.initial_pose = parseInitialPose(options.initial_pose);
  run_options.health = duloc::core::HealthMonitorParams{};  // the live agent's rules and map check
  if (!options.health_out.empty() && !std::ofstream(options.health_out, std::ios::app)) {
    throw std::runtime_error("cannot open '" + options.health_out + "' for --health-out");  // before the run
  }
  duloc::core::PriorMap prior;
  std::optional<duloc::core::MapOccupancy> occupancy;
  {  // lio mode also starts from the prior map (the start-pose refinement), then runs as odometry
    const auto store = duloc::map_tiles::TileStore::open(options.tiles, logger);
    if (!options.evidence_out.empty()) {
      duloc::core::MapOccupancyParams occupancy_params;
      occupancy_params.tile_size = store.manifest().tile_size_m;
      occupancy.emplace(occupancy_params);
    }
    const std::size_t planes = duloc::agent::loadAllTiles(store, prior, occupancy ? &*occupancy : nullptr);
    logger.info("prior map '{}': {} tiles, {} usable planes, {:.1f} MB", store.manifest().map_id,
                store.manifest().tiles.size(), planes, static_cast<double>(prior.memoryBytes()) / 1e6);
  }
  duloc::bag::BagSensorSourceOptions source_options;
  source_options.calibration = calibration;  // its head topics, frames and mounts; /tf_static only without
  duloc::bag::BagSensorSource bag_source(options.bag, source_options, logger);
  duloc::agent::FusingSensorSource source(bag_source, bag_source.calibration());
  duloc::agent::LocalizationRun localization(run_options, &prior, logger);
  if (occupancy) localization.setMapOccupancy(&*occupancy);
  localization.run(source);
  const auto& poses = localization.summary().poses;
  if (poses.empty()) throw std::runtime_error("no pose was estimated (no start pose, or no usable sweep in the bag)");
  duloc::writeTum(options.out, duloc::Trajectory(poses));
  logger.info("wrote {} poses to {}; {} sweeps, median {:.2f} ms per sweep", poses.size(), options.out,
              localization.summary().reports.size(), percentile(localization.summary().sweep_ms, 0.5));
  if (!options.stats.empty()) {
    duloc::agent_app::writeRunStats(options.stats, localization, duloc::agent_app::ReplayStats{mode});
  }
  if (!options.evidence_out.empty()) {
    duloc::agent_app::writeEvidenceCsv(options.evidence_out, localization.summary().reports,
                                       run_options.estimator.evidence_cell);
  }
  if (!options.health_out.empty()) {
    duloc::agent_app::writeHealthCsv(options.health_out, localization.summary().pose_health);
    logger.info("wrote the health of {} poses to {}; final state {}", localization.summary().pose_health.size(),
                options.health_out, duloc::core::toString(localization.health()->verdict().state));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "duloc-agent: DuLoc localization of one vehicle. Offline: --bag --tiles --out (no DDS, as fast "
      "as possible). Live: --vehicle --source (the fleet topics over DDS)"};
  Options options;
  duloc::agent_app::LiveOptions live;
  app.add_option("--bag", options.bag, "offline: rosbag2 directory with /lidar/points, /imu/data, /initialpose");
  app.add_option("--tiles", options.tiles, "offline: prior-map tile store directory");
  app.add_option("--mode", options.mode,
                 "dual (prior + local map), lio (local map only), map (prior map only) [default: estimator.yaml's, "
                 "else dual]")
      ->check(CLI::IsMember({"dual", "lio", "map"}));
  app.add_option("--config", options.config,
                 "vehicle.yaml: the vehicle's calibration [default: vehicle.yaml in the --bag or --source bag: "
                 "directory; the simulator's nominal one with --source sim:]");
  app.add_option("--estimator-config", options.estimator_config,
                 "estimator.yaml: estimator settings [default: the built-in ones]; --mode, --point-budget and "
                 "--evidence-cell override it");
  app.add_option("--out", options.out, "estimated T_map_imu at 100 Hz (TUM)");
  app.add_option("--stats", options.stats, "run statistics (JSON)");
  app.add_option("--initial-pose", options.initial_pose, "offline: start pose x,y,z,yaw (m, m, m, deg); default: the bag's /initialpose");
  app.add_option("--evidence-out", options.evidence_out,
                 "offline: per-sweep map-change evidence (CSV: stamp_ns, cell_m, ix, iy, points, unexplained)");
  app.add_option("--health-out", options.health_out,
                 "offline: per-pose health (CSV: stamp_ns, state, sigma_h_m, sigma_v_m; one row per --out pose; state "
                 "INITIALIZING, TRACKING, DEGRADED, CV or LOST as the live agent judges it; sigmas: one standard "
                 "deviation of the horizontal (worst direction) and vertical position error the filter claims, m)");
  app.add_option("--evidence-cell", options.evidence_cell_m,
                 "offline: [m] edge of the evidence cells (dual mode) [default: estimator.yaml's evidence_cell, 10]")
      ->check(CLI::PositiveNumber);
  app.add_option("--point-budget", options.point_budget,
                 "offline: points per thinned sweep (soft budget: the voxel edge grows above it; 0: none) "
                 "[default: estimator.yaml's preprocess.max_points, 1600]");
  app.add_option("--log-level", options.log_level, "debug, info, warn or error")->capture_default_str();
  app.add_option("--vehicle", live.vehicle, "live: vehicle id (DDS key, rt/duloc/<id>/odom)")->capture_default_str();
  auto* source = app.add_option("--source", live.source, "live: bag:DIR (replayed at --rate) or sim:KEY=VALUE,...");
  app.add_option("--map-server", live.map_server, "live: dds (the tile service) or dir:TILES")->capture_default_str();
  app.add_option("--domain", live.domain, "live: DDS domain 0..232")->capture_default_str();
  app.add_option("--rate", live.rate, "live: replay speed (2: twice real time, 0: as fast as possible)")->capture_default_str();
  app.add_option("--profiles", live.profiles, "live: Fast DDS XML profiles (default: deploy/fastdds/duloc_profiles.xml)");
  app.add_option("--fault", live.faults, "live: extrinsic-yaw:DEG or silent-after:S (repeatable)");
  app.add_option("--start-timeout", live.start_timeout_s, "live: [s] for the manifest and the start tiles")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (*source) {
    if (!options.health_out.empty()) {
      std::cerr << "duloc-agent: --health-out is for the offline form (--bag); the live agent publishes its health\n";
      return 2;
    }
    live.mode = options.mode;
    live.config = options.config;
    live.estimator_config = options.estimator_config;
    live.out = options.out;
    live.stats = options.stats;
    live.log_level = options.log_level;
    if (live.profiles.empty()) live.profiles = duloc::map_service::defaultProfilesFile();
    return duloc::agent_app::runLive(live);
  }
  if (options.bag.empty() || options.tiles.empty() || options.out.empty()) {
    std::cerr << "duloc-agent: give --bag, --tiles and --out (offline) or --source (live)\n";
    return 2;
  }
  try {
    return run(options);
  } catch (const std::exception& error) {
    std::cerr << "duloc-agent: " << error.what() << '\n';
    return 1;
  }
}
