// The FleetReplay role: the stages in order, errors and Ctrl-C turned into exit codes.
#include "duloc/replay/fleet_replay.hpp"

#include <fmt/format.h>

#include "duloc/common/dds_shm_cleanup.hpp"
#include "replay_steps.hpp"

namespace duloc::replay {

namespace fs = std::filesystem;

struct FleetReplay::Impl {
  FleetOptions options;
  Logger logger;
  std::atomic<bool> stop{false};
};

FleetReplay::FleetReplay(const FleetOptions& options, const Logger& logger)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->logger = logger;
}

FleetReplay::~FleetReplay() = default;

void FleetReplay::stop() { impl_->stop = true; }

int FleetReplay::run() {
  const FleetOptions& o = impl_->options;
  const Logger& logger = impl_->logger;
  try {
    o.validate();
    const FaultPlan plan = FaultPlan::parse(o.faults, o.vehicles, o.duration_s);
    for (const Fault& f : plan.faults) logger.info("scheduled fault {}", f.label());
    Toolbox tools{o.bin_dir, o.source_dir, {}};
    fs::create_directories(fs::path(o.out_dir) / "logs");
    tools.security = prepareSecurity(o, tools, logger, impl_->stop);
    const fs::path tiles = prepareTiles(o, tools, logger, impl_->stop);
    fs::copy_file(tiles / "manifest.json", fs::path(o.out_dir) / "tiles_manifest.json",
                  fs::copy_options::overwrite_existing);
    recordDrive(o, plan, tools, logger, impl_->stop);
    FleetRunRecord record = runFleet(o, plan, tools, tiles, logger, impl_->stop);
    // The listener's participant is gone with runFleet's scope: nothing of the run maps a segment
    // now.
    const std::size_t stale = process::removeStaleDdsFiles(record.domain, record.run_start);
    if (stale > 0) logger.info("removed {} shared-memory files the run's processes left", stale);
    const bool passed = writeReport(o, plan, tools, record, logger);
    logger.info("report: {}", (fs::path(o.out_dir) / "report" / "index.html").string());
    if (record.interrupted) return 130;
    if (o.check && !passed) {
      logger.error("the run failed its checks (see {})",
                   (fs::path(o.out_dir) / "report" / "summary.json").string());
      return 1;
    }
    return 0;
  } catch (const Interrupted&) {
    logger.warn("stopped before the fleet ran; no report");
    return 130;
  } catch (const std::exception& error) {
    logger.error("{}", error.what());
    return 2;
  }
}

}  // namespace duloc::replay
