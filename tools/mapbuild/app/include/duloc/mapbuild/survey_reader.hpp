// A survey bag as the map builder reads it: the reference trajectory (ground truth), and the
// sweeps with their per-point object labels, as often as the builder's stages need them.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "duloc/common/logger.hpp"
#include "duloc/common/sensor_data.hpp"
#include "duloc/common/trajectory.hpp"

namespace duloc::mapbuild {

/// The survey cannot be used; the message names the directory or file and what is missing.
class SurveyError : public std::runtime_error {
 public:
  explicit SurveyError(const std::string& message) : std::runtime_error(message) {}
};

struct SurveyReadStats {
  std::size_t sweeps = 0;              ///< sweeps delivered by the last pass
  std::size_t labelled_sweeps = 0;     ///< of which carried matching labels
  std::size_t skipped_messages = 0;    ///< undecodable messages left out (all passes)
  std::size_t mismatched_labels = 0;   ///< label messages of the last pass that matched no sweep (stamp, size)
};

class SurveyReader {
 public:
  /// `survey_dir` is the bag directory (DIR/survey). Ground truth comes from
  /// survey_dir/ground_truth.tum, else from /ground_truth/odom. Throws SurveyError when the
  /// directory, the bag, the /lidar/points topic or any ground truth is missing.
  explicit SurveyReader(const std::string& survey_dir, Logger logger = {});
  ~SurveyReader();
  SurveyReader(const SurveyReader&) = delete;
  SurveyReader& operator=(const SurveyReader&) = delete;

  const Trajectory& groundTruth() const;          ///< T_map_imu
  const std::string& groundTruthSource() const;   ///< the file or topic it came from
  std::size_t sweepCount() const;                 ///< /lidar/points messages in the bag
  bool hasLabels() const;                         ///< the bag has /ground_truth/point_labels

  /// One pass over the sweeps in record order; `object_ids` is filled when a label message
  /// with the sweep's stamp and point count exists, else empty.
  void forEachSweep(const std::function<void(const LidarSweep&)>& visit);
  const SurveyReadStats& stats() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duloc::mapbuild
