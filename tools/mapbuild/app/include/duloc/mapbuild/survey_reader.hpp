// A survey bag as the map builder reads it: the survey's RTK-INS trajectory (/ins/odom), and the
// sweeps with their per-point object labels, as often as the builder's stages need them. It never
// reads ground truth.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "duloc/bag/bag_damage.hpp"
#include "duloc/common/logger.hpp"
#include "duloc/common/sensor_data.hpp"
#include "duloc/common/trajectory.hpp"
#include "duloc/common/vehicle_calibration.hpp"

namespace duloc::mapbuild {

/// The survey cannot be used; the message names the directory or file and what is missing.
class SurveyError : public std::runtime_error {
 public:
  explicit SurveyError(const std::string& message) : std::runtime_error(message) {}
};

struct SurveyReadStats {
  std::size_t sweeps = 0;            ///< sweeps delivered by the last pass
  std::size_t labelled_sweeps = 0;   ///< of which carried matching labels
  std::size_t skipped_messages = 0;  ///< undecodable messages left out (all passes)
  std::size_t mismatched_labels =
      0;  ///< label messages of the last pass that matched no sweep (stamp, size)
};

class SurveyReader {
 public:
  /// `survey_dir` is the bag directory (DIR/survey). The reference poses are the INS solution
  /// on /ins/odom. The sweeps are each head's own topic (the calibration's heads), fused in
  /// `lidar` with the calibration's mounts and clock offsets as the agent fuses them; a bag of
  /// fused /lidar/points is read as it is. Throws SurveyError when the directory, the bag, every
  /// sweep topic or /ins/odom (at least two poses) is missing. `calibration` may be null (only
  /// fused sweeps are read then) and must outlive the constructor only.
  explicit SurveyReader(const std::string& survey_dir, Logger logger = {},
                        const VehicleCalibration* calibration = nullptr);
  ~SurveyReader();
  SurveyReader(const SurveyReader&) = delete;
  SurveyReader& operator=(const SurveyReader&) = delete;

  const Trajectory& insTrajectory() const;  ///< T_map_imu as the INS reports it
  const std::string& insSource() const;     ///< "<survey_dir> /ins/odom"
  /// The INS's own mean reported 1 sigma over the survey: position per axis [m], attitude per axis
  /// [rad].
  double insPositionSigma() const;
  double insAngleSigma() const;
  std::size_t sweepCount() const;  ///< sweeps of the busiest head topic (or /lidar/points)
  bool hasLabels() const;          ///< the bag has the sweeps' /ground_truth/.../point_labels
  /// Whether the sweeps are each head's own topic, fused here (else the bag's fused /lidar/points).
  bool fusesHeads() const;
  /// Fuses the later passes with `calibration`'s mounts and clock offsets (the heads' frames and
  /// topics as before: a calibrated copy of the constructor's). Throws std::invalid_argument when
  /// the survey's sweeps are not fused here or the heads' frames differ.
  void setCalibration(const VehicleCalibration& calibration);

  /// One pass over the sweeps in record order; `object_ids` is filled when a label message
  /// with the sweep's stamp and point count exists, else empty.
  void forEachSweep(const std::function<void(const LidarSweep&)>& visit);
  const SurveyReadStats& stats() const;
  /// What of the survey bag could not be read (empty when intact): a damaged bag is read around,
  /// and the passes so far have met what it found.
  bag::BagDamage damage() const;
  /// [ns] the bag's first receive time (the damage report's times are seconds after it).
  StampNs bagStart() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duloc::mapbuild
