// The live duloc-agent: options to AgentConfig, signals to Agent::stop() (see live_agent.hpp).
#include "live_agent.hpp"

#include <pthread.h>
#include <signal.h>

#include <iostream>
#include <stdexcept>
#include <thread>

#include "agent_files.hpp"
#include "duloc/agent_fleet/agent.hpp"
#include "duloc/common/statistics.hpp"
#include "duloc/config/estimator_config.hpp"
#include "run_stats_json.hpp"

namespace duloc::agent_app {

namespace {

double faultValue(const std::string& fault, const std::string& name) {
  const std::string value = fault.substr(name.size() + 1);
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size()) {
    throw std::invalid_argument("--fault " + fault + ": " + name + " needs a number");
  }
  return v;
}

void applyFault(const std::string& fault, agent_fleet::AgentConfig& config) {
  if (fault.rfind("extrinsic-yaw:", 0) == 0) {
    config.extrinsic_yaw_fault_deg = faultValue(fault, "extrinsic-yaw");
  } else if (fault.rfind("silent-after:", 0) == 0) {
    config.silent_after_s = faultValue(fault, "silent-after");
    if (config.silent_after_s < 0.0) throw std::invalid_argument("--fault silent-after: S >= 0");
  } else {
    throw std::invalid_argument("--fault '" + fault +
                                "': expected extrinsic-yaw:DEG or silent-after:S");
  }
}

agent_fleet::AgentConfig toConfig(const LiveOptions& options, const Logger& logger) {
  agent_fleet::AgentConfig config;
  config.vehicle_id = options.vehicle;
  config.source = agent_fleet::parseSourceSpec(options.source);
  if (config.source.kind == agent_fleet::SourceSpec::Kind::kBag || !options.config.empty()) {
    config.calibration = readCalibrationFile(options.config, config.source.bag_dir, logger);
  }
  config.estimator = readEstimatorFile(options.estimator_config, logger);
  config.map_server = agent_fleet::parseMapServerSpec(options.map_server);
  config.domain_id = options.domain;
  config.rate = options.rate;
  config.mode = options.mode.empty() ? config.estimator.mode : duloc::config::parseMatchMode(options.mode);
  config.out = options.out;
  config.profiles_file = options.profiles;
  config.start_timeout_s = options.start_timeout_s;
  for (const std::string& fault : options.faults) applyFault(fault, config);
  return config;
}

/// What the fleet side of the run counted, for the run statistics.
LiveStats liveStats(const std::string& vehicle_id, const agent_fleet::RunEnd& end) {
  const agent_fleet::ReporterCounters& published = end.reporter.counters();
  LiveStats stats;
  stats.vehicle_id = vehicle_id;
  stats.poses_published = published.poses_published;
  stats.health_published = published.health_published;
  stats.suppressed_by_fault = published.suppressed;
  stats.map_checks = published.map_checks;
  stats.map_check_ms_median = median(end.reporter.mapCheckMs());
  stats.final_state = core::toString(end.reporter.verdict().state);
  stats.final_reason = end.reporter.verdict().reason;
  stats.manifest_version = end.tiles.manifest_version;
  stats.tiles_loaded = end.tiles.tiles_loaded;
  stats.tile_requests = end.tiles.requests_sent;
  return stats;
}

/// Writes --stats when a run that tracked ends; none without --stats.
agent_fleet::RunEndSink statsWriter(const LiveOptions& options) {
  if (options.stats.empty()) return {};
  return [path = options.stats, vehicle = options.vehicle](const agent_fleet::RunEnd& end) {
    writeRunStats(path, end.run, liveStats(vehicle, end));
  };
}

}  // namespace

int runLive(const LiveOptions& options) {
  // Block the stop signals in every thread (DDS threads inherit the mask); one thread waits
  // for them and stops the agent, so nothing runs inside an asynchronous signal handler.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGUSR1);  // our own "run ended" wake-up of the waiting thread
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  const Logger logger(makeStderrSink(), "duloc-agent " + options.vehicle,
                      parseLogLevel(options.log_level));
  int code = 0;
  try {
    agent_fleet::Agent agent(toConfig(options, logger), logger, statsWriter(options));
    std::thread waiter([&] {
      int signal = 0;
      sigwait(&signals, &signal);
      if (signal != SIGUSR1) {
        logger.info("signal {}: stopping", signal == SIGINT ? "SIGINT" : "SIGTERM");
        agent.stop();
      }
    });
    try {
      agent.run();
    } catch (const std::exception& error) {
      std::cerr << "duloc-agent: " << error.what() << '\n';
      code = 1;
    }
    pthread_kill(waiter.native_handle(), SIGUSR1);
    waiter.join();
  } catch (const std::exception& error) {
    std::cerr << "duloc-agent: " << error.what() << '\n';
    code = 1;
  }
  return code;
}

}  // namespace duloc::agent_app
