// The fleet of the network-fault tests (see fleet_in_namespaces.hpp).
#include "fleet_in_namespaces.hpp"

#include <cstdlib>

#include "monitor_processes.hpp"

namespace duloc::netns_testing {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

void FleetInNamespaces::SetUpTestSuite() {
  // The scripts lock: ctest may run this suite's cases in parallel, and the first makes them.
  const std::string command = std::string(DULOC_NETNS_FIXTURE_SCRIPT) + " " + DULOC_NETNS_BIN_DIR +
                              " " + yard().string() + " " + drive().string();
  ASSERT_EQ(std::system(command.c_str()), 0) << "fixture: " << command;
}

fs::path FleetInNamespaces::yard() { return DULOC_NETNS_YARD_FIXTURE; }
fs::path FleetInNamespaces::drive() { return DULOC_NETNS_DRIVE_FIXTURE; }
std::string FleetInNamespaces::program(const std::string& name) {
  return std::string(DULOC_NETNS_BIN_DIR) + "/" + name;
}

process::ChildProcess& FleetInNamespaces::startMapServer() {
  return spawn(
      "office", "mapserver",
      {program("duloc-mapserver"), "--tiles", (yard() / "tiles").string(), "--log-level", "info"});
}

int FleetInNamespaces::startMonitor() {
  monitor_ = &spawn("office", "monitor",
                    {program("duloc-monitor"), "--http", "0", "--log-interval", "2", "--no-db"});
  using Set = monitor::testing::MonitorProcessSet;
  const int port = Set::waitForHttpPort(*monitor_);
  if (port <= 0 || !Set::waitForLog(*monitor_, "coverage", milliseconds(30000))) return -1;
  return port;
}

process::ChildProcess& FleetInNamespaces::startAgent(const std::string& vehicle,
                                                     const fs::path& bag) {
  return spawn(
      "vehicle", vehicle,
      {program("duloc-agent"), "live", "--vehicle", vehicle, "--source", "bag:" + bag.string(),
       "--map-server", "dds", "--rate", "1", "--out", (dir() / (vehicle + ".tum")).string(),
       "--stats", (dir() / (vehicle + ".json")).string(), "--log-level", "info"});
}

nlohmann::json FleetInNamespaces::vehicle(int port, const std::string& id) const {
  const auto fleet = getJson("office", port, "/api/fleet");
  if (fleet.contains("vehicles")) {
    for (const auto& v : fleet["vehicles"]) {
      if (v["vehicle_id"] == id) return v;
    }
  }
  return nlohmann::json::object();
}

std::vector<nlohmann::json> FleetInNamespaces::alerts(int port, const std::string& alert_id,
                                                      const std::string& list) const {
  const auto all = getJson("office", port, "/api/alerts");
  std::vector<nlohmann::json> out;
  if (all.contains(list)) {
    for (const auto& a : all[list]) {
      if (a["alert_id"] == alert_id) out.push_back(a);
    }
  }
  return out;
}

}  // namespace duloc::netns_testing
