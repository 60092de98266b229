// What the agent leaves behind when it ends: the 100 Hz on-board trajectory (TUM, T_map_imu),
// and the run for its caller's statistics (see run_end.hpp).
#pragma once

#include "duloc/agent/agent.hpp"
#include "duloc/agent/run_end.hpp"

namespace duloc::agent {

/// Writes config.out when set, then hands `end` to `on_end` when set; throws std::runtime_error
/// naming the file when it cannot be written.
void writeOutputs(const AgentConfig& config, const RunEnd& end, const RunEndSink& on_end,
                  const Logger& logger);

}  // namespace duloc::agent
