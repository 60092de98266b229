// What the agent leaves behind when it ends: the 100 Hz on-board trajectory (TUM, T_map_imu) and
// the run statistics (JSON, units in the key names).
#pragma once

#include "duloc/localization/localization_run.hpp"
#include "duloc/agent/agent.hpp"
#include "duloc/agent/vehicle_reporter.hpp"
#include "duloc/tile_client/tile_client.hpp"

namespace duloc::agent {

/// Writes config.out and config.stats when set; throws std::runtime_error naming the file when
/// it cannot be written.
void writeOutputs(const AgentConfig& config, const localization::LocalizationRun& run,
                  const VehicleReporter& reporter, const tile_client::TileClientStats& tiles,
                  const Logger& logger);

}  // namespace duloc::agent
