// --out of the live agent and the end of its run to the caller (see agent_outputs.hpp).
#include "duloc/agent/agent_outputs.hpp"

#include "duloc/common/tum.hpp"

namespace duloc::agent {

void writeOutputs(const AgentConfig& config, const RunEnd& end, const RunEndSink& on_end,
                  const Logger& logger) {
  const auto& summary = end.run.summary();
  if (!config.out.empty()) {
    if (summary.poses.empty()) {
      logger.warn("no pose was estimated: {} not written", config.out);
    } else {
      writeTum(config.out, Trajectory(summary.poses));
      logger.info("wrote {} poses (100 Hz T_map_imu) to {}", summary.poses.size(), config.out);
    }
  }
  if (on_end) on_end(end);
}

}  // namespace duloc::agent
