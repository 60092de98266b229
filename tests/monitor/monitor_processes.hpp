// The fixture of the monitor's multi-process tests and the browser test driver: a map server
// over a synthetic tile store, duloc-monitor with --http 0, and the scripted fleet, all on a DDS
// domain of the test's own; every child is killed on teardown and its /dev/shm files removed.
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

class MonitorProcessFixture : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  mst::ChildProcess& spawn(const std::string& name, std::vector<std::string> argv);
  mst::ChildProcess& startMapServer();
  mst::ChildProcess& startMonitor(const std::vector<std::string>& extra);
  mst::ChildProcess& startScript(int vehicles, double duration_s,
                                 const std::vector<std::string>& events);

  /// The port the monitor logged ("http port N"), -1 when it did not within 30 s.
  static int waitForHttpPort(mst::ChildProcess& monitor);
  static bool waitForLog(mst::ChildProcess& p, const std::string& text,
                         std::chrono::milliseconds timeout);

  mst::TempDir dir_{"monitor_processes"};
  int domain_ = 0;
  std::vector<std::unique_ptr<mst::ChildProcess>> processes_;
  std::set<std::string> shm_;
};

}  // namespace duloc::monitor::testing
