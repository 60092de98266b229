// The fleet of the network-fault tests: the map server and the monitor in the "office" host, one
// agent in the "vehicle" host, on the small yard (tests/wire/make_yard_fixture.sh) and its 60 s
// drive (make_drive_fixture.sh), made once per build folder; and what the tests read of them.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "netns_processes.hpp"

namespace duloc::netns_testing {

class FleetInNamespaces : public NetnsProcesses {
 protected:
  static void SetUpTestSuite();
  std::vector<std::string> hosts() const override { return {"office", "vehicle"}; }

  static std::filesystem::path yard();   ///< survey, map, tiles/ and the 20 s drive d/
  static std::filesystem::path drive();  ///< the 60 s drive, d/IGV01
  static std::string program(const std::string& name);

  /// duloc-mapserver on the yard's tiles, in the office.
  process::ChildProcess& startMapServer();
  /// duloc-monitor (--http 0, no database) in the office; waits until it serves HTTP and holds
  /// the manifest, returns its port (-1: it did not within 30 s, its log says why).
  int startMonitor();
  /// duloc-agent live in the vehicle on `bag` at its recorded rate, its trajectory in
  /// dir()/<vehicle>.tum and statistics in dir()/<vehicle>.json.
  process::ChildProcess& startAgent(const std::string& vehicle, const std::filesystem::path& bag);

  /// The vehicle's entry of the monitor's /api/fleet (an empty object while it has none).
  nlohmann::json vehicle(int port, const std::string& id) const;
  /// The alerts `alert_id` (e.g. "OFFLINE/IGV01") in the list `list` ("active" or
  /// "recent_cleared") of the monitor's /api/alerts.
  std::vector<nlohmann::json> alerts(int port, const std::string& alert_id,
                                     const std::string& list) const;

  process::ChildProcess* monitor_ = nullptr;
};

}  // namespace duloc::netns_testing
