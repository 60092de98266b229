// The offline agent's per-sweep map-change evidence as CSV, for tuning the MAP_STALE rule offline
// (tools/bench/map_stale_replay.py): one row per sweep and evidence cell.
#pragma once

#include <string>
#include <vector>

#include "duloc/core/estimator.hpp"

namespace duloc::agent_app {

/// Writes `stamp_ns,cell_m,ix,iy,points,unexplained,unoccupied` rows (cell (ix, iy) spans
/// [ix * cell_m, (ix + 1) * cell_m) in map x, likewise y; core::ChangeEvidence's counts). Throws
/// naming the file when it cannot.
void writeEvidenceCsv(const std::string& path, const std::vector<core::SweepReport>& reports,
                      double cell_m);

}  // namespace duloc::agent_app
