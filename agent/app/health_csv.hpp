// The offline agent's per-pose health as CSV (duloc-agent --health-out): one row per output pose,
// the same poses as the TUM trajectory, with the state the live agent would have reported and the
// position uncertainty the filter claimed.
#pragma once

#include <string>
#include <vector>

#include "duloc/localization/localization_run.hpp"

namespace duloc::agent_app {

/// The state as the file spells it: INITIALIZING, TRACKING, DEGRADED, CV (kCvFallback), LOST.
const char* toCsvName(core::HealthState state);

/// Writes `stamp_ns,state,sigma_h_m,sigma_v_m` and one row per entry (sigmas in metres, 4
/// decimals). Throws std::runtime_error naming the file when it cannot.
void writeHealthCsv(const std::string& path, const std::vector<localization::PoseHealth>& rows);

}  // namespace duloc::agent_app
