// duloc-mapbuild's first stage: the survey vehicle's head mounts self-calibrated from the survey
// (HeadCalibrator on a thinned copy of every sweep, fused with the nominal mounts), before the
// map is built with the calibrated ones.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>

#include "duloc/common/logger.hpp"
#include "duloc/common/vehicle_calibration.hpp"
#include "duloc/mapbuild/calibration_samples.hpp"
#include "duloc/mapbuild/head_calibrator.hpp"
#include "duloc/mapbuild/survey_reader.hpp"

namespace duloc::mapbuild {

struct HeadCalibrationStageParams {
  bool enabled = true;
  /// Points kept over the whole survey; spread evenly over its sweeps and heads (at most
  /// samples.points_per_head per head and sweep) [points]. 40 B each.
  std::size_t max_samples = 2'000'000;
  CalibrationSampleParams samples;
  HeadCalibrationParams solver;

  /// Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
};

struct HeadCalibrationOutcome {
  HeadCalibrationResult result;
  VehicleCalibration calibrated;  ///< the nominal calibration with the corrected T_base_head
  std::size_t samples = 0;
  std::size_t sweeps = 0;
  double sample_s = 0.0;  ///< [s] reading and thinning the survey
  double solve_s = 0.0;   ///< [s] the calibration (and its jackknife)
};

/// One pass over `survey` (fused with `nominal`, as it was constructed) and the calibration.
HeadCalibrationOutcome calibrateHeads(SurveyReader& survey, const VehicleCalibration& nominal,
                                      const HeadCalibrationStageParams& params,
                                      const Logger& logger);

/// The report's `head_calibration`: per head the correction (rotation [rad], translation [m] in
/// the head frame, T_base_head = T_nominal * (Exp(rotation), translation)), its sigmas, and the
/// solver's iterations, observability and timing.
nlohmann::json toJson(const HeadCalibrationOutcome& outcome,
                      const HeadCalibrationStageParams& params);

}  // namespace duloc::mapbuild
