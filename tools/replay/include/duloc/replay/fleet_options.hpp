// Settings of one fleet replay (duloc-fleet), with defaults and units; filled from the command
// line at the edge and validated once.
#pragma once

#include <cstdint>
#include <string>

namespace duloc::replay {

struct FleetOptions {
  std::string world = "port";  ///< simulator preset: port or yard
  std::uint64_t seed = 1;      ///< world seed (the survey and its map are cached per seed)
  /// duloc-sim --realism of the survey and the drive day: real (every error a real port has),
  /// ideal, or a list of sources. The map is cached per realism too.
  std::string realism = "real";
  std::uint64_t day_seed = 0;      ///< drive day seed; 0: derived from seed
  int vehicles = 32;               ///< IGV01..IGVnn
  double duration_s = 600.0;       ///< [s] of simulated drive
  double changed = 0.3;            ///< share of container slots changed since the survey
  int dynamic = 20;                ///< other IGVs and trucks
  std::string faults = "default";  ///< see fault_plan.hpp
  std::string out_dir;             ///< run directory (required)
  std::string cache_dir;           ///< survey / map / tiles cache; empty: $HOME/.cache/duloc-fleet
  int domain = -1;                 ///< DDS domain; < 0: derived from the process id (1..200)
  int http_port = 8080;            ///< dashboard port of the monitor (0: any free port)
  std::string bind = "127.0.0.1";  ///< dashboard address
  double rate = 1.0;               ///< replay speed: sensor seconds per wall second (> 0)
  std::string bin_dir;     ///< where duloc-sim, duloc-agent, ... are; empty: beside duloc-fleet
  std::string source_dir;  ///< the source tree (plots, dashboard, profiles); empty: built-in path
  std::string python = "/usr/bin/python3";  ///< runs the report plots
  double start_timeout_s = 60.0;            ///< [s] for the agents' manifest and start tiles
  /// [s] of wall time between two agents' starts: flattens the start-up burst (bag opening,
  /// tiles, first sweeps) that stalled every agent at once when all started together; 0: at once.
  double agent_stagger_s = 0.5;
  bool check = false;  ///< exit code reflects the run's accuracy and alert checks
  /// DDS-Security on every process (deploy/security/README.md); off: the fleet runs unsecured.
  bool security = true;
  /// Existing material (make-fleet-security.sh) with every vehicle; empty: made once in the cache
  /// (CACHE/security) and kept.
  std::string security_dir;
  std::string log_level = "info";

  /// Throws std::invalid_argument naming the field.
  void validate() const;
  /// World-specific survey settings: sweeps kept per second and the longest survey [s].
  double surveySweepRate() const { return world == "port" ? 0.5 : 1.0; }
  double surveyDuration() const { return world == "port" ? 9000.0 : 3000.0; }
};

}  // namespace duloc::replay
