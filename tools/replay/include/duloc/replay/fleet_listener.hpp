// The fleet replay's own DDS reader: every FleetAlert transition the monitor publishes, the
// arrival of every vehicle's VehiclePose (to map the monitor's wall clock onto each vehicle's
// sensor time, to show which vehicles are up, and to count the pose traffic), and the per-tile
// change evidence of every VehicleHealth (which tiles the fleet saw well enough to judge).
// Thread-safe.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "duloc/common/logger.hpp"

namespace duloc::replay {

struct AlertSample {
  std::string alert_id;
  std::string kind;
  std::string vehicle;
  std::string tile;
  bool active = false;
  std::int64_t raised_ns = 0;   ///< monitor wall clock
  std::int64_t cleared_ns = 0;  ///< monitor wall clock, 0 while active
  double value = 0.0;
  std::string message;
};

struct VehicleTraffic {
  std::uint64_t poses = 0;
  std::uint64_t pose_bytes = 0;       ///< serialized payload
  std::int64_t first_arrival_ns = 0;  ///< wall clock
  std::int64_t last_arrival_ns = 0;
  std::int64_t last_stamp_ns = 0;  ///< sensor clock of the newest pose
  /// Longest wall time between two consecutive pose arrivals, and how many exceeded 1 s (the
  /// monitor's OFFLINE limit): the stalls a busy host put on the vehicle's publishing.
  std::int64_t max_gap_ns = 0;
  std::uint64_t gaps_over_1s = 0;
  /// (arrival wall ns, sensor stamp ns) of every 5th pose: the vehicle's clock mapping, which
  /// follows the replay as it is (an agent that falls behind included).
  std::vector<std::pair<std::int64_t, std::int64_t>> clock;
};

/// What the vehicles reported about one tile (VehicleHealth change evidence), summed over the run.
struct TileEvidence {
  std::map<std::string, std::uint64_t> points_by_vehicle;  ///< matched points per vehicle
  std::uint64_t points = 0;
  std::uint64_t unexplained = 0;  ///< of those, not explained by the prior map
};

class FleetListener {
 public:
  /// `rate`: the replay speed (sensor seconds per wall second); `security_dir`: the fleet's
  /// DDS-Security material (the listener is its read-only `observer`), empty: unsecured. Throws
  /// std::runtime_error naming the DDS entity it cannot create.
  FleetListener(int domain, const std::string& profiles, const std::string& security_dir,
                double rate, const Logger& logger = {});
  ~FleetListener();
  FleetListener(const FleetListener&) = delete;
  FleetListener& operator=(const FleetListener&) = delete;

  std::vector<AlertSample> alerts() const;
  std::map<std::string, VehicleTraffic> traffic() const;
  std::map<std::string, TileEvidence> tileEvidence() const;
  /// Vehicles with a pose within the last `window_s` of wall time.
  int vehiclesUp(double window_s = 2.0) const;
  /// Sensor time [ns] of `vehicle` at monitor wall time `wall_ns`: interpolated between its pose
  /// arrivals, extrapolated at the replay rate before the first and after the last (a silent
  /// vehicle's clock runs on); the fleet's median mapping for a vehicle never heard of.
  std::int64_t sensorTimeAt(const std::string& vehicle, std::int64_t wall_ns) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

std::int64_t wallNowNs();

}  // namespace duloc::replay
