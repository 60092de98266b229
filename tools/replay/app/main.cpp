// duloc-fleet: the whole fleet end to end over DDS on loopback, with a report.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include "duloc/common/logger.hpp"
#include "duloc/common/stop_signals.hpp"
#include "duloc/replay/fleet_replay.hpp"

namespace {

std::filesystem::path ownDirectory(const char* argv0) {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::absolute(argv0).parent_path() : self.parent_path();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "duloc-fleet: simulate a port day for a fleet, localize every vehicle with its own "
      "duloc-agent "
      "against duloc-mapserver, watch them with duloc-monitor, and report (DIR/report/index.html)"};
  duloc::replay::FleetOptions o;
  app.add_option("--world", o.world, "port or yard")->capture_default_str();
  app.add_option("--seed", o.seed, "world seed (the survey and prior map are cached per seed)")
      ->capture_default_str();
  app.add_option("--realism", o.realism,
                 "the simulated world: real (calibration, clock, sensor, vehicle, survey and port "
                 "errors), ideal, or "
                 "a comma-separated list of those sources (duloc-sim --realism)")
      ->capture_default_str();
  app.add_option("--day-seed", o.day_seed, "drive day seed; 0: derived from --seed")
      ->capture_default_str();
  app.add_option("--vehicles", o.vehicles, "IGV01..IGVnn, at most 32")->capture_default_str();
  app.add_option("--duration", o.duration_s, "[s] simulated drive")->capture_default_str();
  app.add_option("--changed", o.changed, "share of container slots changed since the survey")
      ->capture_default_str();
  app.add_option("--dynamic", o.dynamic, "other IGVs and trucks")->capture_default_str();
  app.add_option("--faults", o.faults,
                 "none, default, or a comma list of imu-dropout:IGVnn:START:DUR, "
                 "lidar-blackout:IGVnn:START:DUR, "
                 "drift:IGVnn, silent:IGVnn:START, server-restart:START[:DOWN]")
      ->capture_default_str();
  app.add_option("--out", o.out_dir, "run directory (bags, per-vehicle estimates, logs, report)")
      ->required();
  app.add_option("--cache", o.cache_dir, "survey/map/tile cache (default ~/.cache/duloc-fleet)");
  app.add_option("--domain", o.domain, "DDS domain; default: derived from the process id");
  app.add_option("--http", o.http_port, "dashboard port (0: any free port)")->capture_default_str();
  app.add_option("--bind", o.bind, "dashboard address")->capture_default_str();
  app.add_option("--rate", o.rate, "replay speed (sensor seconds per wall second)")
      ->capture_default_str();
  app.add_option("--bin", o.bin_dir,
                 "directory of the duloc programs (default: beside duloc-fleet)");
  app.add_option("--source-dir", o.source_dir, "source tree (plots, dashboard, DDS profiles)")
      ->capture_default_str();
  app.add_option("--start-timeout", o.start_timeout_s, "[s] for each agent's start tiles")
      ->capture_default_str();
  app.add_option("--agent-stagger", o.agent_stagger_s,
                 "[s] between two agents' starts (0: all at once)")
      ->capture_default_str();
  app.add_flag("--check", o.check, "exit 1 unless the run met its accuracy and alert checks");
  bool no_security = false;
  app.add_flag("--no-security", no_security, "run the fleet without DDS-Security");
  app.add_option("--security", o.security_dir,
                 "DDS-Security material to use (default: made once in the cache)");
  app.add_option("--log-level", o.log_level, "debug, info, warn or error")->capture_default_str();
  o.source_dir = DULOC_SOURCE_DIR;
  CLI11_PARSE(app, argc, argv);
  o.security = !no_security;
  if (o.bin_dir.empty()) o.bin_dir = ownDirectory(argv[0]).string();

  // Ctrl-C / SIGTERM: a waiting thread turns the signal into stop(), the run still reports.
  const sigset_t signals = duloc::blockStopSignals();
  const duloc::Logger logger(duloc::makeStderrSink(), "duloc-fleet",
                             duloc::parseLogLevel(o.log_level));
  duloc::replay::FleetReplay replay(o, logger);
  std::thread waiter([&] {
    int received = 0;
    sigwait(&signals, &received);
    if (received != SIGUSR1) replay.stop();
  });
  const int code = replay.run();
  pthread_kill(waiter.native_handle(), SIGUSR1);  // wakes the waiter if no signal came
  waiter.join();
  return code;
}
