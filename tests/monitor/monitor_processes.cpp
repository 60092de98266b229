// The monitor test processes (see monitor_processes.hpp).
#include "monitor_processes.hpp"

#include <algorithm>
#include <regex>
#include <thread>

namespace duloc::monitor::testing {

using std::chrono::milliseconds;

MonitorProcessSet::MonitorProcessSet(int domain)
    : domain_(domain < 0 ? mst::testDomain() : domain), processes_(domain_, dir_.path()) {
  mst::SyntheticStoreParams params;
  params.tiles_x = 4;
  params.tiles_y = 2;
  params.points_per_tile = 500;
  mst::writeSyntheticStore(dir_.path() / "tiles", params);
}

process::ChildProcess& MonitorProcessSet::spawn(const std::string& name,
                                                std::vector<std::string> argv) {
  return processes_.spawn(name, std::move(argv));
}

process::ChildProcess& MonitorProcessSet::startMapServer(const std::filesystem::path& tiles,
                                                         const std::vector<std::string>& extra) {
  const auto store = tiles.empty() ? dir_.path() / "tiles" : tiles;
  std::vector<std::string> argv{DULOC_MAPSERVER_BIN, "--tiles", store.string()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return spawn("mapserver", argv);
}

std::vector<std::string> MonitorProcessSet::monitorArgv(const std::vector<std::string>& extra) {
  std::vector<std::string> argv{DULOC_MONITOR_BIN, "--http", "0", "--log-interval", "2"};
  // A test's monitor keeps no database unless the test gives one: never the user's.
  if (std::find(extra.begin(), extra.end(), "--db") == extra.end()) argv.push_back("--no-db");
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

process::ChildProcess& MonitorProcessSet::startMonitor(const std::vector<std::string>& extra,
                                                       const std::string& name) {
  monitor_ = &spawn(name, monitorArgv(extra));
  return *monitor_;
}

process::ChildProcess& MonitorProcessSet::startScript(int vehicles, double duration_s,
                                                      const std::vector<std::string>& events,
                                                      const std::vector<std::string>& extra,
                                                      const std::string& name) {
  std::vector<std::string> argv{DULOC_FLEET_SCRIPT_BIN, "--vehicles", std::to_string(vehicles),
                                "--duration", std::to_string(duration_s)};
  for (const auto& e : events) argv.insert(argv.end(), {"--event", e});
  argv.insert(argv.end(), extra.begin(), extra.end());
  return spawn(name, argv);
}

int MonitorProcessSet::startMapAndMonitor(const std::vector<std::string>& monitor_args,
                                          const std::filesystem::path& tiles,
                                          const std::vector<std::string>& mapserver_args) {
  startMapServer(tiles, mapserver_args);
  startMonitor(monitor_args);
  const int port = waitForHttpPort(*monitor_);
  if (port <= 0 || !waitForLog(*monitor_, "coverage", milliseconds(30000))) return -1;
  return port;
}

bool MonitorProcessSet::waitForLog(process::ChildProcess& p, const std::string& text,
                                   milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (p.errors().find(text) == std::string::npos) {
    if (std::chrono::steady_clock::now() > deadline || !p.running()) {
      return p.errors().find(text) != std::string::npos;
    }
    std::this_thread::sleep_for(milliseconds(20));
  }
  return true;
}

int MonitorProcessSet::waitForHttpPort(process::ChildProcess& monitor) {
  if (!waitForLog(monitor, "http port ", milliseconds(30000))) return -1;
  std::smatch match;
  const std::string errors = monitor.errors();
  if (!std::regex_search(errors, match, std::regex("http port ([0-9]+)"))) return -1;
  return std::stoi(match[1]);
}

}  // namespace duloc::monitor::testing
