// `duloc-agent replay`: one vehicle localized offline from a rosbag2 bag against a prior-map tile
// store, as fast as possible and without DDS; writes the 100 Hz T_map_imu trajectory (TUM), the
// run statistics, the per-sweep map-change evidence and the per-pose health.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "shared_options.hpp"

namespace duloc::agent_app {

struct ReplayOptions {
  SharedOptions shared;
  std::string bag;           ///< rosbag2 directory
  std::string tiles;         ///< prior-map tile store directory
  std::string initial_pose;  ///< x,y,z,yaw (m, m, m, deg); empty: the bag's /initialpose
  std::string evidence_out;  ///< per-sweep map-change evidence (CSV); empty: none
  std::string health_out;    ///< per-pose health (CSV); empty: none
  /// [m] grid of the map-change evidence; the command line's overrides estimator.yaml's
  std::optional<double> evidence_cell_m;
  /// points per thinned sweep (the estimator's soft budget; 0: none); overrides estimator.yaml's
  std::optional<std::size_t> point_budget;
};

/// Adds the replay's own options (not the shared ones) to `command`, none of them required.
void addReplayOptions(CLI::App& command, ReplayOptions& options);

/// The `replay` subcommand of `app` with the shared and the replay options; --bag, --tiles and
/// --out required.
CLI::App* addReplayCommand(CLI::App& app, ReplayOptions& options);

/// Localizes the bag and writes the outputs; returns the exit code (errors are printed).
int runReplay(const ReplayOptions& options);

}  // namespace duloc::agent_app
