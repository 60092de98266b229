// What the agent leaves behind when it ends: the 100 Hz on-board trajectory (TUM, T_map_imu) and
// the run statistics (JSON, units in the key names).
#pragma once

#include "duloc/agent/localization_run.hpp"
#include "duloc/agent_fleet/agent.hpp"
#include "duloc/agent_fleet/vehicle_reporter.hpp"
#include "duloc/tile_client/tile_client.hpp"

namespace duloc::agent_fleet {

/// Writes config.out and config.stats when set; throws std::runtime_error naming the file when
/// it cannot be written.
void writeOutputs(const AgentConfig& config, const agent::LocalizationRun& run,
                  const VehicleReporter& reporter, const tile_client::TileClientStats& tiles,
                  const Logger& logger);

}  // namespace duloc::agent_fleet
