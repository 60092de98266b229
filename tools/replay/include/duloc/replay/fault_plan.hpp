// The faults a fleet replay injects, when and into which vehicle, and what the fleet monitor is
// expected to say about each. Times are seconds of simulated time after the drive's start.
//
// SPEC (duloc-fleet --faults): "none", "default", or a comma-separated list of
//   imu-dropout:IGVnn:START:DURATION     the vehicle's IMU stops (simulator)
//   lidar-blackout:IGVnn:START:DURATION  both LiDAR heads return nothing (simulator)
//   drift:IGVnn                          the vehicle runs its estimator as odometry only (lio)
//   silent:IGVnn:START                   the agent stops publishing (process keeps running)
//   server-restart:START[:DOWN]          the map server is stopped and started DOWN s later (3)
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace duloc::replay {

enum class FaultKind { kImuDropout, kLidarBlackout, kDrift, kSilent, kServerRestart };

const char* toString(FaultKind kind);

struct Fault {
  FaultKind kind = FaultKind::kImuDropout;
  std::string vehicle;        ///< "IGVnn"; empty for server-restart
  double start_s = 0.0;       ///< [s] of simulated time (drift: 0, from the start)
  double duration_s = 0.0;    ///< [s] dropout/blackout length, server downtime
  std::string label() const;  ///< "lidar-blackout:IGV03:300:8"
};

struct FaultPlan {
  std::vector<Fault> faults;

  /// Throws std::invalid_argument naming the item at fault (bad syntax, unknown vehicle, a time
  /// outside the drive).
  static FaultPlan parse(const std::string& spec, int vehicles, double duration_s);
  /// A plan exercising every fault kind on a fleet of `vehicles` over `duration_s`, leaving
  /// IGV01 (and every vehicle from IGV05 on) healthy.
  static FaultPlan defaults(int vehicles, double duration_s);

  /// duloc-sim drive arguments ("--vehicle-fault", "IGV02:imu-dropout:150:5", ...).
  std::vector<std::string> simulatorArguments() const;
  /// Extra duloc-agent arguments of one vehicle (--mode lio, --fault silent-after:S).
  std::vector<std::string> agentArguments(const std::string& vehicle) const;
  std::optional<Fault> serverRestart() const;
  /// Vehicles that no fault touches.
  std::vector<std::string> healthyVehicles(int vehicles) const;
};

/// "IGV07" for 7.
std::string vehicleName(int index_from_one);

}  // namespace duloc::replay
