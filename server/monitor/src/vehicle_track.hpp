// What the model keeps per vehicle: the accepted writer (to tell duplicate ids apart) and its DDS
// endpoints (for their liveliness), the last pose and health, the per-vehicle rules and the health
// history (internal to the monitor core).
#pragma once

#include <deque>
#include <optional>
#include <string>

#include "duloc/monitor/fleet_model.hpp"

namespace duloc::monitor::detail {

struct VehicleTrack {
  VehicleTrack(std::string vehicle_id, const FleetModelParams& params)
      : id(std::move(vehicle_id)),
        drift(params.drift),
        offline(params.offline),
        sensor_fault(params.sensor_fault),
        out_of_map(params.out_of_map),
        outdated_tile(params.outdated_tile) {}

  /// True when `sample_writer` is this vehicle's writer, or takes over from one silent for
  /// longer than `silence_s`; false for a second live writer of the same id (a duplicate).
  bool acceptWriter(std::uint64_t sample_writer, StampNs now_ns, double silence_s) {
    if (sample_writer == 0 || writer == 0 || sample_writer == writer ||
        now_ns - writer_seen_ns > fromSeconds(silence_s)) {
      if (sample_writer != 0) writer = sample_writer;
      writer_seen_ns = now_ns;
      return true;
    }
    return false;
  }

  std::string id;
  std::uint64_t writer = 0;
  StampNs writer_seen_ns = 0;
  std::uint64_t pose_endpoint = 0;    ///< the DDS writer of its accepted poses (0: unknown)
  std::uint64_t health_endpoint = 0;  ///< the DDS writer of its accepted health reports
  std::uint64_t duplicate_samples = 0;
  std::optional<PoseReport> pose;
  StampNs last_pose_ns = 0;
  std::optional<HealthReport> health;
  StampNs last_health_ns = 0;
  std::uint64_t poses = 0;
  std::uint64_t healths = 0;
  DriftRule drift;
  OfflineRule offline;
  SensorFaultRule sensor_fault;
  OutOfMapRule out_of_map;
  OutdatedTileRule outdated_tile;
  std::deque<HealthPoint> history;
  std::optional<int> recorded_state;  ///< the last state the recorder saw (FleetRecorder)
  StampNs sampled_ns = 0;             ///< monitor clock of the last recorded pose sample
};

}  // namespace duloc::monitor::detail
