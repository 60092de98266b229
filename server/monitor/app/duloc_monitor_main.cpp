// duloc-monitor: the fleet monitor and its dashboard.
//   duloc-monitor [--domain N] [--http PORT] [--bind ADDR] [--dashboard DIR] [--profiles XML]
// --http 0 picks a free port (logged as "http port N"). SIGINT / SIGTERM stop it cleanly.
#include <pthread.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <thread>

#include "duloc/common/logger.hpp"
#include "duloc/common/stop_signals.hpp"
#include "duloc/monitor/dashboard_server.hpp"
#include "duloc/monitor/fleet_monitor.hpp"
#include "duloc/wire/dds_qos.hpp"
#include "duloc/wire/domain.hpp"

namespace {

void addRuleOptions(CLI::App& app, duloc::monitor::FleetModelParams& p) {
  app.add_option("--offline-after", p.offline.after_s, "[s] silence that raises OFFLINE")
      ->capture_default_str();
  app.add_option("--drift-offset", p.drift.offset_raise_m, "[m] map check offset raising DRIFT")
      ->capture_default_str();
  app.add_option("--outdated-grace", p.outdated_tile.grace_s,
                 "[s] an outdated tile version in use this long raises MAP_STALE")
      ->capture_default_str();
  app.add_option("--stale-share", p.map_stale.share_raise,
                 "unexplained share of a 10 m sub-cell's points that counts as stale evidence")
      ->capture_default_str();
  app.add_option("--imu-rate", p.sensor_fault.imu_nominal_hz, "[Hz] nominal IMU rate")
      ->capture_default_str();
  app.add_option("--lidar-rate", p.sensor_fault.lidar_nominal_hz, "[Hz] nominal LiDAR rate")
      ->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  const sigset_t stop_signals = duloc::blockStopSignals();
  CLI::App app{"duloc-monitor: the DuLoc Fleet monitor (alerts over DDS) and its dashboard"};
  std::string level = "info";
  duloc::monitor::FleetMonitorConfig config;
  config.participant.name = "duloc-monitor";
  config.participant.profiles_file = duloc::wire::defaultProfilesFile();
  duloc::monitor::DashboardConfig http;
  http.static_dir = DULOC_DASHBOARD_DIR;
  app.add_option("--domain", config.participant.domain_id, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, duloc::wire::kMaxDomainId));
  app.add_option("--http", http.port, "dashboard HTTP port (0: any free port)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  app.add_option("--bind", http.bind_address, "dashboard bind address")->capture_default_str();
  app.add_option("--dashboard", http.static_dir, "directory of the dashboard page")
      ->capture_default_str()
      ->check(CLI::ExistingDirectory);
  app.add_option("--profiles", config.participant.profiles_file,
                 "Fast DDS XML profiles (missing: built-in QoS)")
      ->capture_default_str();
  app.add_option("--name", config.participant.name, "participant name")->capture_default_str();
  app.add_option("--log-interval", config.log_interval_s, "[s] fleet state log period (0: off)")
      ->capture_default_str();
  app.add_option("--log-level", level, "debug, info, warn, error")->capture_default_str();
  addRuleOptions(app, config.model);
  CLI11_PARSE(app, argc, argv);

  try {
    const duloc::Logger logger(duloc::makeStderrSink(), "duloc-monitor",
                               duloc::parseLogLevel(level));
    duloc::monitor::FleetMonitor monitor(config, logger);
    duloc::monitor::DashboardServer dashboard(
        http, [&monitor] { return monitor.snapshot(); }, logger.child("dashboard"));
    dashboard.bind();
    std::thread http_thread([&dashboard] { dashboard.run(); });
    std::thread watcher([&monitor, &logger, stop_signals] {
      int signal_number = 0;
      sigwait(&stop_signals, &signal_number);
      if (signal_number != SIGUSR1) logger.info("signal {}: stopping", signal_number);
      monitor.stop();
    });
    monitor.run();
    dashboard.stop();
    http_thread.join();
    pthread_kill(watcher.native_handle(), SIGUSR1);  // wakes the watcher if no signal came
    watcher.join();
    return monitor.stats().write_failures == 0 ? 0 : 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "duloc-monitor: %s\n", e.what());
    return 1;
  }
}
