// The head calibration stage: sample the survey, calibrate, log and report.
#include "duloc/mapbuild/head_calibration_stage.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "duloc/common/angles.hpp"
#include "duloc/mapbuild/progress.hpp"

namespace duloc::mapbuild {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void logEstimate(const Logger& logger, const std::string& head, const HeadMountEstimate& e) {
  const Eigen::Vector3d r = e.correction.rotation_rad / kRadPerDeg;
  const Eigen::Vector3d rs = e.rotation_sigma_rad / kRadPerDeg;
  const Eigen::Vector3d t = 1e3 * e.correction.translation_m;
  const Eigen::Vector3d ts = 1e3 * e.translation_sigma_m;
  logger.info(
      "head {}: rotation [{:+.4f} {:+.4f} {:+.4f}] deg (sigma {:.4f} {:.4f} {:.4f}), translation "
      "[{:+.1f} {:+.1f} {:+.1f}] mm (sigma {:.1f} {:.1f} {:.1f}), in the head frame",
      head, r.x(), r.y(), r.z(), rs.x(), rs.y(), rs.z(), t.x(), t.y(), t.z(), ts.x(), ts.y(),
      ts.z());
}

}  // namespace

void HeadCalibrationStageParams::validate() const {
  if (max_samples < 1000)
    throw std::invalid_argument("HeadCalibrationStageParams.max_samples must be >= 1000");
  samples.validate();
  solver.validate();
}

HeadCalibrationOutcome calibrateHeads(SurveyReader& survey, const VehicleCalibration& nominal,
                                      const HeadCalibrationStageParams& params,
                                      const Logger& logger) {
  params.validate();
  HeadCalibrationOutcome out;
  const auto start = std::chrono::steady_clock::now();
  CalibrationSampleParams sample_params = params.samples;
  const std::size_t per_sweep =
      params.max_samples / std::max<std::size_t>(1, survey.sweepCount() * nominal.heads.size());
  sample_params.points_per_head = static_cast<int>(std::clamp<std::size_t>(
      per_sweep, 1, static_cast<std::size_t>(params.samples.points_per_head)));
  CalibrationSamples samples(nominal, survey.insTrajectory(), sample_params);
  {
    ProgressMeter progress(logger, "head calibration: sampling", survey.sweepCount());
    survey.forEachSweep([&](const LidarSweep& sweep) {
      samples.addSweep(sweep);
      progress.tick();
    });
    out.sample_s = progress.finish();
  }
  out.samples = samples.size();
  out.sweeps = samples.sweeps();
  const auto solve_start = std::chrono::steady_clock::now();
  out.result = HeadCalibrator(params.solver).calibrate(samples);
  out.solve_s = secondsSince(solve_start);
  out.calibrated = nominal;
  for (std::size_t h = 0; h < nominal.heads.size(); ++h) {
    out.calibrated.heads[h].T_base_head =
        out.result.heads[h].correction.applyTo(nominal.heads[h].T_base_head);
    logEstimate(logger, nominal.heads[h].name, out.result.heads[h]);
  }
  logger.info(
      "head calibration: {} of {} directions observed, {} iterations ({}), {} samples of {} "
      "sweeps, "
      "rms residual {:.1f} -> {:.1f} mm, {:.1f} s",
      out.result.observed_dofs, out.result.estimated_dofs, out.result.iterations,
      out.result.converged ? "converged" : "not converged", out.samples, out.sweeps,
      1e3 * out.result.history.front().rms_residual_m,
      1e3 * out.result.history.back().rms_residual_m, secondsSince(start));
  return out;
}

nlohmann::json toJson(const HeadCalibrationOutcome& outcome,
                      const HeadCalibrationStageParams& params) {
  const HeadCalibrationResult& r = outcome.result;
  nlohmann::json heads = nlohmann::json::array();
  for (std::size_t h = 0; h < r.heads.size(); ++h) {
    const HeadMountEstimate& e = r.heads[h];
    heads.push_back({{"name", outcome.calibrated.heads[h].name},
                     {"frame_id", outcome.calibrated.heads[h].frame_id},
                     {"rotation_rad", vec(e.correction.rotation_rad)},
                     {"translation_m", vec(e.correction.translation_m)},
                     {"rotation_sigma_rad", vec(e.rotation_sigma_rad)},
                     {"translation_sigma_m", vec(e.translation_sigma_m)},
                     {"formal_rotation_sigma_rad", vec(e.formal_rotation_sigma_rad)},
                     {"formal_translation_sigma_m", vec(e.formal_translation_sigma_m)}});
  }
  nlohmann::json history = nlohmann::json::array();
  for (const CalibrationIteration& it : r.history) {
    nlohmann::json corrections = nlohmann::json::array();
    for (const MountCorrection& c : it.corrections) {
      corrections.push_back(
          {{"rotation_rad", vec(c.rotation_rad)}, {"translation_m", vec(c.translation_m)}});
    }
    history.push_back({{"rms_residual_m", it.rms_residual_m},
                       {"corrections", corrections},
                       {"planes", it.planes},
                       {"points", it.points},
                       {"max_step_rotation_rad", it.max_step_rotation_rad},
                       {"max_step_translation_m", it.max_step_translation_m}});
  }
  std::vector<double> ratios(r.information_ratios.data(),
                             r.information_ratios.data() + r.information_ratios.size());
  const HeadCalibrationParams& p = params.solver;
  return {
      {"enabled", true},
      {"convention",
       "T_base_head = T_base_head_nominal * (Exp(rotation_rad), translation_m), in the head frame"},
      {"heads", heads},
      {"iterations", r.iterations},
      {"converged", r.converged},
      {"estimated_dofs", r.estimated_dofs},
      {"observed_dofs", r.observed_dofs},
      {"information_ratios", ratios},
      {"history", history},
      {"samples", outcome.samples},
      {"sweeps", outcome.sweeps},
      {"parameters",
       {{"voxel_m", p.planes.voxel_m},
        {"max_plane_thickness_m", p.planes.max_plane_thickness_m},
        {"cauchy_m", p.planes.cauchy_m},
        {"prior_rotation_sigma_deg", p.prior_rotation_sigma_rad / kRadPerDeg},
        {"prior_translation_sigma_m", p.prior_translation_sigma_m},
        {"estimate_translation", p.estimate_translation},
        {"min_information_ratio", p.min_information_ratio},
        {"jackknife_blocks", p.jackknife_blocks},
        {"max_samples", params.max_samples}}},
      {"timing", {{"sample_s", outcome.sample_s}, {"solve_s", outcome.solve_s}}}};
}

}  // namespace duloc::mapbuild
