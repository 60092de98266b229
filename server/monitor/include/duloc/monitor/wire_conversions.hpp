// Between the fleet's wire types (wire/idl/duloc/fleet.idl, the map manifest) and the monitor
// core's reports and alerts. Enum values cross as they are (the core checks them).
#pragma once

#include <duloc/wire/gen/fleet.h>

#include <cstdint>
#include <string>

#include "duloc/map_tiles/tile_catalog.hpp"
#include "duloc/monitor/alert.hpp"
#include "duloc/monitor/fleet_snapshot.hpp"
#include "duloc/monitor/reports.hpp"

namespace duloc::monitor {

/// `writer`: identifies the publishing participant (writerId()), 0 when unknown.
PoseReport fromWire(const msg::VehiclePose& sample, std::uint64_t writer);
HealthReport fromWire(const msg::VehicleHealth& sample, std::uint64_t writer);
MapTiles fromCatalog(const map_tiles::TileCatalog& catalog);

msg::FleetAlert toWire(const Alert& alert);
msg::FleetStatus toWire(const FleetSnapshot& snapshot, const std::string& monitor_id);

/// A 64-bit FNV-1a hash of the 12-byte GUID prefix of a writer: the same for every writer of one
/// participant (an agent's pose and health), different between two agents using the same id.
std::uint64_t writerId(const std::uint8_t (&guid_prefix)[12]);

}  // namespace duloc::monitor
