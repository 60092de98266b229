// What one simulator run makes: world, day, fleet, traffic, faults and output. Filled from the
// duloc-sim command line; every field has a default and a unit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "duloc/common/time.hpp"

namespace duloc::sim {

enum class SimDay { kSurvey, kDrive };

/// A half-open time window [start, start + duration) in seconds after the scenario start.
struct TimeWindow {
  double start_s = 0.0;     ///< [s]
  double duration_s = 0.0;  ///< [s]
  bool contains(double t_s) const { return t_s >= start_s && t_s < start_s + duration_s; }
};

/// Parses "START:DURATION" (seconds, both >= 0, duration > 0); throws std::invalid_argument naming
/// the text.
TimeWindow parseTimeWindow(const std::string& text);

struct FaultSchedule {
  std::vector<TimeWindow> imu_dropouts;    ///< no IMU samples inside
  std::vector<TimeWindow> lidar_dropouts;  ///< no sweeps inside (both heads)
  int dead_lidar_head = -1;         ///< 0 (front left) or 1 (rear right) never returns; -1 none
  double imu_jitter_sigma_s = 0.0;  ///< Gaussian stamp jitter of the IMU driver [s]
};

/// Faults of one fleet vehicle only, on top of the fleet-wide FaultSchedule.
struct VehicleFault {
  int vehicle = 0;  ///< fleet index from 0 (IGV01 is 0)
  bool imu = true;  ///< true: IMU dropout; false: LiDAR dropout (both heads)
  TimeWindow window;
};

/// Parses "IGVnn:imu-dropout:START:DURATION" or "IGVnn:lidar-dropout:START:DURATION"; throws
/// std::invalid_argument naming the text.
VehicleFault parseVehicleFault(const std::string& text);

/// The error sources of the `real` world (what a real fleet gets wrong), each switchable on its
/// own so that an error budget can measure one at a time. `ideal` turns every one off.
struct RealismSources {
  bool calibration = true;  ///< true IMU and head mounts differ from the nominal drawing values
  bool clocks = true;       ///< head clock offsets and drift to the IMU, IMU stamp jitter
  bool lidar =
      true;  ///< per-laser offsets, range noise with range and incidence, mixed pixels, dropouts
  bool imu = true;  ///< datasheet IMU: bias instability, random walk, scale factor, misalignment,
                    ///< vibration
  bool vehicle = true;  ///< suspension pitch and roll, bumps over crane rails, rough pavement
  bool survey = true;   ///< the survey's RTK-INS error (datum, multipath near stacks), traffic
                        ///< during the survey
  bool port =
      true;  ///< open areas, ships at the quay, a drive day that ages the map as a port does

  static RealismSources ideal();
  static RealismSources real() { return {}; }
  bool anyOn() const;
  /// "calibration,clocks,...": the names of the sources that are on ("none" when none is).
  std::string names() const;
};

/// "real", "ideal", or a comma-separated list of source names (only those on); throws
/// std::invalid_argument naming an unknown name.
RealismSources parseRealism(const std::string& text);

struct SimConfig {
  SimDay day = SimDay::kDrive;
  std::string world = "yard";  ///< preset: "yard" (~300 m x 200 m) or "port" (~1540 m x 600 m)
  std::uint64_t seed = 1;      ///< world seed: same seed, same static world for survey and drive
  std::uint64_t day_seed =
      0;             ///< seed of the drive day (changes, routes, noise); 0: derived from seed
  int vehicles = 1;  ///< fleet vehicles IGV01..IGVnn (drive)
  double duration_s =
      60.0;  ///< [s] drive length; survey: until every lane is covered, at most this
  double changed_fraction = 0.0;  ///< share of container slots changed since the survey, 0..1
  int dynamic_objects = 0;        ///< other IGVs and trucks driving during the run
  double survey_sweep_rate_hz =
      2.0;  ///< survey bags keep this many sweeps per second (map building)
  FaultSchedule faults;
  std::vector<VehicleFault> vehicle_faults;              ///< per-vehicle dropouts (drive)
  StampNs start_stamp = 1'767'225'600LL * kNsPerSecond;  ///< 2026-01-01T00:00:00Z
  bool compress = true;      ///< zstd per message, as rosbag2's MESSAGE mode
  bool point_labels = true;  ///< record /ground_truth/point_labels (object id per point)
  std::string out_dir;       ///< output root (world.json, survey/ or IGVnn/)
  RealismSources realism;    ///< default: every error source of a real port on

  /// Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
  std::uint64_t effectiveDaySeed() const;
};

/// "IGV01".."IGV32": two-digit vehicle ids (shared conventions).
std::string vehicleId(int index_from_one);

}  // namespace duloc::sim
