// --out and --stats of the live agent (see agent_outputs.hpp).
#include "duloc/agent/agent_outputs.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "duloc/common/statistics.hpp"
#include "duloc/common/tum.hpp"

namespace duloc::agent {

void writeOutputs(const AgentConfig& config, const localization::LocalizationRun& run,
                  const VehicleReporter& reporter, const tile_client::TileClientStats& tiles,
                  const Logger& logger) {
  const auto& summary = run.summary();
  if (!config.out.empty()) {
    if (summary.poses.empty()) {
      logger.warn("no pose was estimated: {} not written", config.out);
    } else {
      writeTum(config.out, Trajectory(summary.poses));
      logger.info("wrote {} poses (100 Hz T_map_imu) to {}", summary.poses.size(), config.out);
    }
  }
  if (config.stats.empty()) return;
  const auto& counters = run.estimator().counters();
  const ReporterCounters& published = reporter.counters();
  const nlohmann::json json = {{"vehicle_id", config.vehicle_id},
                               {"frames", summary.reports.size()},
                               {"frame_ms_median", median(summary.sweep_ms)},
                               {"frame_cpu_ms_median", median(summary.sweep_cpu_ms)},
                               {"frame_cpu_ms_mean", mean(summary.sweep_cpu_ms)},
                               {"imu_ms_mean", localization::imuMsMean(summary)},
                               {"estimator_ms_per_period", localization::estimatorMsPerPeriod(summary)},
                               {"poses", summary.poses.size()},
                               {"cv_poses", summary.cv_poses},
                               {"poses_published", published.poses_published},
                               {"health_published", published.health_published},
                               {"suppressed_by_fault", published.suppressed},
                               {"map_checks", published.map_checks},
                               {"map_check_ms_median", median(reporter.mapCheckMs())},
                               {"final_state", core::toString(reporter.verdict().state)},
                               {"final_reason", reporter.verdict().reason},
                               {"imu_used", counters.imu_used},
                               {"imu_duplicate", counters.imu_duplicate},
                               {"imu_out_of_order", counters.imu_out_of_order},
                               {"sweeps_skipped", counters.sweeps_skipped},
                               {"manifest_version", tiles.manifest_version},
                               {"tiles_loaded", tiles.tiles_loaded},
                               {"tile_requests", tiles.requests_sent}};
  std::ofstream out(config.stats);
  out << json.dump(1) << '\n';
  if (!out) throw std::runtime_error("cannot write '" + config.stats + "'");
}

}  // namespace duloc::agent
