// The processes of the monitor's multi-process tests, browser test and benchmark: a map server
// over a synthetic tile store (4 x 2 tiles of 50 m), duloc-monitor with --http 0, and the
// scripted fleet, all on one DDS domain; the destructor stops what is left and removes the
// /dev/shm files they leave (mst::DomainProcesses).
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "map_service_support.hpp"

namespace duloc::monitor::testing {

namespace mst = map_service::testing;

class MonitorProcessSet {
 public:
  /// `domain` < 0: one derived from the pid.
  explicit MonitorProcessSet(int domain = -1);
  MonitorProcessSet(const MonitorProcessSet&) = delete;
  MonitorProcessSet& operator=(const MonitorProcessSet&) = delete;

  /// Appends "--domain N" to argv; output goes to <dir>/<name>.out and .err.
  process::ChildProcess& spawn(const std::string& name, std::vector<std::string> argv);
  /// Serves `tiles` (default: the synthetic store), with `extra` arguments.
  process::ChildProcess& startMapServer(const std::filesystem::path& tiles = {},
                                        const std::vector<std::string>& extra = {});
  /// duloc-monitor with --http 0 and `extra` (--no-db unless `extra` has --db); it becomes
  /// monitor(). `name` names its output files (a restarted monitor takes another).
  process::ChildProcess& startMonitor(const std::vector<std::string>& extra,
                                      const std::string& name = "monitor");
  /// The scripted fleet; `extra` options (--first N) and a `name` of its own for a second one.
  process::ChildProcess& startScript(int vehicles, double duration_s,
                                     const std::vector<std::string>& events,
                                     const std::vector<std::string>& extra = {},
                                     const std::string& name = "script");
  /// Notes the Fast DDS files `child` maps now, for removal at the end: before a SIGKILL.
  void noteShmFiles(const process::ChildProcess& child) { processes_.noteShmFiles(child); }

  /// Starts the map server (on `tiles`, default the synthetic store) and the monitor, and waits
  /// until the monitor serves HTTP and holds the manifest; returns the port, -1 on timeout
  /// (the monitor's log then says why: monitor()->errors()).
  int startMapAndMonitor(const std::vector<std::string>& monitor_args,
                         const std::filesystem::path& tiles = {},
                         const std::vector<std::string>& mapserver_args = {});
  process::ChildProcess* monitor() const { return monitor_; }

  /// The port the monitor logged ("http port N"), -1 when it did not within 30 s.
  static int waitForHttpPort(process::ChildProcess& monitor);
  static bool waitForLog(process::ChildProcess& p, const std::string& text,
                         std::chrono::milliseconds timeout);

  int domain() const { return domain_; }
  const std::filesystem::path& dir() const { return dir_.path(); }

 private:
  static std::vector<std::string> monitorArgv(const std::vector<std::string>& extra);

  mst::TempDir dir_{"monitor_processes"};
  int domain_ = 0;
  mst::DomainProcesses processes_;
  process::ChildProcess* monitor_ = nullptr;
};

/// The gtest fixture over one process set.
class MonitorProcessFixture : public ::testing::Test, public MonitorProcessSet {};

}  // namespace duloc::monitor::testing
