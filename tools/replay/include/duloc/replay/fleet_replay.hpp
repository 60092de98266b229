// The FleetReplay role (duloc-fleet): the whole fleet end to end with real processes over DDS on
// loopback. run() (1) makes or reuses the cached survey, prior map and tiles of the world seed,
// (2) records the drive day of every vehicle with the simulator (bags, ground truth, the faults
// the simulator injects), (3) starts duloc-mapserver and duloc-monitor on a DDS domain of its
// own, then one duloc-agent per vehicle replaying its bag at --rate, (4) injects the process
// faults (a map-server restart; silent and drifting vehicles are agent options), shows progress,
// (5) stops everything (at the end of the bags, or on stop()) and writes DIR/report/.
#pragma once

#include <atomic>
#include <memory>

#include "duloc/common/logger.hpp"
#include "duloc/replay/fleet_options.hpp"

namespace duloc::replay {

class FleetReplay {
 public:
  FleetReplay(const FleetOptions& options, const Logger& logger);
  ~FleetReplay();

  /// The exit code: 0 on a complete run (with --check: only if every check passed), 1 on failed
  /// checks, 2 on an error, 130 when stopped. Never throws.
  int run();
  /// From any thread (a signal handler's): ends the run early, still writing the report.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duloc::replay
