// The end of a live run as the Agent hands it to its caller: the estimator's run with what the
// reporter published and the tile client counted (duloc-agent writes its --stats from it).
#pragma once

#include <functional>
#include <optional>

#include "duloc/agent/vehicle_reporter.hpp"
#include "duloc/bag/bag_damage.hpp"
#include "duloc/localization/localization_run.hpp"
#include "duloc/tile_client/tile_client.hpp"

namespace duloc::agent {

struct RunEnd {
  const localization::LocalizationRun& run;
  const VehicleReporter& reporter;
  tile_client::TileClientStats tiles;
  /// What of the bag could not be read (a bag source only; empty when intact).
  std::optional<bag::BagDamage> bag_damage;
};

/// Called once when a run that tracked ends: at the end of its source, on stop(), and after a
/// failure mid-run before the error goes on. What it throws leaves Agent::run().
using RunEndSink = std::function<void(const RunEnd&)>;

}  // namespace duloc::agent
