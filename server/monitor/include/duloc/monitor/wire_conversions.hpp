// Between the fleet's wire types (wire/idl/duloc/fleet.idl, the map manifest) and the monitor
// core's reports and alerts. Enum values cross as they are (the core checks them).
#pragma once

#include <duloc/wire/gen/fleet.h>
#include <fastdds/rtps/common/Guid.h>

#include <cstdint>
#include <string>

#include "duloc/map_tiles/tile_catalog.hpp"
#include "duloc/monitor/alert.hpp"
#include "duloc/monitor/fleet_snapshot.hpp"
#include "duloc/monitor/reports.hpp"

namespace duloc::monitor {

/// `writer`: identifies the publishing participant (writerId()), `endpoint` the DDS writer itself
/// (endpointId()); 0 when unknown.
PoseReport fromWire(const msg::VehiclePose& sample, std::uint64_t writer,
                    std::uint64_t endpoint = 0);
HealthReport fromWire(const msg::VehicleHealth& sample, std::uint64_t writer,
                      std::uint64_t endpoint = 0);
MapTiles fromCatalog(const map_tiles::TileCatalog& catalog);

msg::FleetAlert toWire(const Alert& alert);
msg::FleetStatus toWire(const FleetSnapshot& snapshot, const std::string& monitor_id);

/// A 64-bit FNV-1a hash of the 12-byte GUID prefix of a writer: the same for every writer of one
/// participant (an agent's pose and health), different between two agents using the same id.
std::uint64_t writerId(const std::uint8_t (&guid_prefix)[12]);
/// The same hash over the whole GUID (prefix and entity id): one DDS writer, as its samples and its
/// liveliness changes name it.
std::uint64_t endpointId(const eprosima::fastrtps::rtps::GUID_t& guid);

}  // namespace duloc::monitor
