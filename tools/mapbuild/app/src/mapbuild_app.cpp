// duloc-mapbuild: reads the survey as often as the builder's stages need, scores the removal
// against the simulator's labels, writes the map and the report.
#include "duloc/mapbuild/mapbuild_app.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "duloc/bag/bag_damage_json.hpp"
#include "duloc/config/vehicle_config.hpp"
#include "duloc/mapbuild/pcd_io.hpp"
#include "duloc/mapbuild/progress.hpp"
#include "duloc/mapbuild/removal_score.hpp"
#include "duloc/mapbuild/survey_reader.hpp"
#include "duloc/mapbuild/world_labels.hpp"

namespace duloc::mapbuild {
namespace fs = std::filesystem;

namespace {

std::string defaultWorldJson(const std::string& survey_dir) {
  const fs::path candidate = fs::path(survey_dir).lexically_normal().parent_path() / "world.json";
  return fs::exists(candidate) ? candidate.string() : std::string();
}

void writeJson(const std::string& path, const nlohmann::json& json) {
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp);
    if (!out) throw std::runtime_error("cannot write the report '" + path + "'");
    out << json.dump(1) << '\n';
    if (!out) throw std::runtime_error("error while writing the report '" + path + "'");
  }
  fs::rename(temp, path);
}

/// "head calibration: front_left rotation [...] deg, translation [...] mm; ...", or "" when off.
std::string headCalibrationSummary(const nlohmann::json& calibration) {
  if (!calibration.at("enabled").get<bool>()) return "";
  std::string text = "head calibration (in the head frames):";
  for (const nlohmann::json& head : calibration.at("heads")) {
    const auto& r = head.at("rotation_rad");
    const auto& t = head.at("translation_m");
    text += fmt::format(
        " {} rotation [{:+.3f} {:+.3f} {:+.3f}] deg, translation [{:+.1f} {:+.1f} {:+.1f}] mm;",
        head.at("name").get<std::string>(), r[0].get<double>() / kRadPerDeg,
        r[1].get<double>() / kRadPerDeg, r[2].get<double>() / kRadPerDeg, 1e3 * t[0].get<double>(),
        1e3 * t[1].get<double>(), 1e3 * t[2].get<double>());
  }
  return text + fmt::format(" {} of {} directions observed, {} iterations\n",
                            calibration.at("observed_dofs").get<int>(),
                            calibration.at("estimated_dofs").get<int>(),
                            calibration.at("iterations").get<int>());
}

}  // namespace

void applyCalibration(MapBuildConfig& config, const VehicleCalibration& calibration) {
  config.deskew.sensors.p_lidar_head.clear();
  for (const LidarHeadCalibration& head : calibration.heads) {
    if (head.rings != calibration.heads.front().rings) {
      throw std::invalid_argument(fmt::format(
          "vehicle calibration: head '{}' has {} rings, '{}' {}: the fused sweep's "
          "rings cannot be split by head",
          head.name, head.rings, calibration.heads.front().name, calibration.heads.front().rings));
    }
    config.deskew.sensors.p_lidar_head.push_back(head.T_base_head.translation());
  }
  if (!calibration.heads.empty())
    config.deskew.sensors.rings_per_head = calibration.heads.front().rings;
  config.T_lidar_imu = calibration.imu.T_base_imu;
  config.calibration = calibration;
}

MapBuildApp::MapBuildApp(MapBuildConfig config, Logger logger)
    : config_(std::move(config)), logger_(std::move(logger)) {
  config_.builder.validate();
  if (config_.head_calibration.enabled) config_.head_calibration.validate();
  if (!config_.head_calibration.enabled && !config_.calibration_out.empty()) {
    throw std::invalid_argument("a calibrated vehicle calibration ('" + config_.calibration_out +
                                "') was asked for, but the head calibration is off");
  }
  if (config_.refine) config_.refine_params.validate();
  if (config_.out_pcd.empty()) throw std::invalid_argument("MapBuildConfig.out_pcd is empty");
}

nlohmann::json MapBuildApp::calibrateHeadMounts(SurveyReader& survey, nlohmann::json& timing) {
  if (!config_.head_calibration.enabled) return {{"enabled", false}};
  if (!survey.fusesHeads()) {
    if (!config_.calibration_out.empty()) {
      throw std::runtime_error("survey '" + config_.survey_dir +
                               "' has no per-head sweeps (only /lidar/points): its " +
                               "heads cannot be calibrated, so there is no calibration for '" +
                               config_.calibration_out + "'");
    }
    logger_.warn(
        "head calibration skipped: the survey's sweeps are fused already (/lidar/points), not by "
        "head");
    return {{"enabled", false}, {"skipped", "the survey has no per-head sweeps"}};
  }
  const HeadCalibrationOutcome outcome =
      calibrateHeads(survey, config_.calibration, config_.head_calibration, logger_);
  applyCalibration(config_, outcome.calibrated);
  survey.setCalibration(config_.calibration);
  timing["head_calibration_s"] = outcome.sample_s + outcome.solve_s;
  nlohmann::json report = toJson(outcome, config_.head_calibration);
  if (!config_.calibration_out.empty()) {
    config::writeVehicleCalibration(config_.calibration_out, outcome.calibrated);
    logger_.info("calibrated vehicle calibration written to {}", config_.calibration_out);
    report["calibration_out"] = config_.calibration_out;
  }
  return report;
}

nlohmann::json MapBuildApp::run() {
  const auto start = std::chrono::steady_clock::now();
  SurveyReader survey(config_.survey_dir, logger_,
                      config_.calibration.heads.empty() ? nullptr : &config_.calibration);
  const std::string world_json =
      config_.world_json.empty() ? defaultWorldJson(config_.survey_dir) : config_.world_json;
  std::optional<WorldLabels> labels;
  if (!world_json.empty()) labels = WorldLabels::read(world_json);
  if (!labels || !survey.hasLabels()) {
    logger_.warn("no {}: dynamic removal is not scored",
                 labels ? "/ground_truth/point_labels in the bag" : "world.json");
  }
  const Trajectory& reference = survey.insTrajectory();
  const Eigen::Isometry3d T_imu_lidar = config_.T_lidar_imu.inverse();
  logger_.info("survey {}: {} sweeps, reference poses {} ({} poses, {:.1f} s)", config_.survey_dir,
               survey.sweepCount(), survey.insSource(), reference.size(),
               toSeconds(reference.endStamp() - reference.startStamp()));

  nlohmann::json timing;
  const nlohmann::json head_calibration = calibrateHeadMounts(survey, timing);
  std::vector<std::pair<StampNs, Eigen::Isometry3d>> corrections;
  std::size_t refine_matched = 0;
  if (config_.refine) {
    // The refiner's prior is what the INS says of itself.
    RefineParams refine_params = config_.refine_params;
    refine_params.prior_position_sigma_m = std::max(survey.insPositionSigma(), 1e-3);
    refine_params.prior_angle_sigma_rad = std::max(survey.insAngleSigma(), 1e-4);
    ScanRefiner refiner(refine_params);
    ProgressMeter mapping(logger_, "refine 1/2 plane map", survey.sweepCount());
    survey.forEachSweep([&](const LidarSweep& sweep) {
      refiner.addToMap(deskewSweep(sweep, reference, T_imu_lidar, config_.deskew));
      mapping.tick();
    });
    timing["refine_map_s"] = mapping.finish();
    ProgressMeter progress(logger_, "refine 2/2 scan-to-map", survey.sweepCount());
    survey.forEachSweep([&](const LidarSweep& sweep) {
      const RefineResult result =
          refiner.align(deskewSweep(sweep, reference, T_imu_lidar, config_.deskew));
      corrections.emplace_back(sweep.stamp, result.T_correction);
      if (result.correspondences >=
          static_cast<std::size_t>(config_.refine_params.min_correspondences))
        ++refine_matched;
      progress.tick();
    });
    timing["refine_align_s"] = progress.finish();
  }
  std::size_t sweep_index = 0;
  auto deskew = [&](const LidarSweep& sweep) {
    Eigen::Isometry3d T_correction = Eigen::Isometry3d::Identity();
    if (!corrections.empty()) {
      if (sweep_index >= corrections.size() || corrections[sweep_index].first != sweep.stamp) {
        throw std::runtime_error("survey '" + config_.survey_dir + "' changed between passes");
      }
      T_correction = corrections[sweep_index].second;
    }
    ++sweep_index;
    return deskewSweep(sweep, reference, T_imu_lidar, config_.deskew, T_correction);
  };

  MapBuilder builder(config_.builder);
  {
    ProgressMeter progress(logger_, "stage 1/3 occupancy", survey.sweepCount());
    sweep_index = 0;
    survey.forEachSweep([&](const LidarSweep& sweep) {
      builder.addOccupancy(deskew(sweep));
      progress.tick();
    });
    timing["occupancy_s"] = progress.finish();
  }
  {
    ProgressMeter progress(logger_, "stage 2/3 free space", survey.sweepCount());
    sweep_index = 0;
    survey.forEachSweep([&](const LidarSweep& sweep) {
      builder.addFreeSpace(deskew(sweep));
      progress.tick();
    });
    timing["free_space_s"] = progress.finish();
  }
  std::optional<RemovalScore> score;
  if (labels && survey.hasLabels()) score.emplace(*labels);
  std::size_t raw_points = 0;
  std::size_t dropped_no_pose = 0;
  std::size_t dropped_too_close = 0;
  std::size_t sweeps_used = 0;
  std::vector<Eigen::Vector3f> removed_points;
  std::vector<std::uint32_t> removed_labels;
  {
    ProgressMeter progress(logger_, "stage 3/3 classify and accumulate", survey.sweepCount());
    sweep_index = 0;
    survey.forEachSweep([&](const LidarSweep& sweep) {
      const DeskewedSweep deskewed = deskew(sweep);
      const std::vector<std::uint8_t> removed = builder.accumulate(deskewed);
      if (score) score->add(sweep.object_ids, deskewed.source_index, removed);
      if (!config_.removed_pcd.empty()) {
        for (std::size_t i = 0; i < removed.size(); ++i) {
          if (removed[i] == 0) continue;
          removed_points.push_back(deskewed.p_map[i]);
          removed_labels.push_back(
              sweep.object_ids.empty() ? 0U : sweep.object_ids[deskewed.source_index[i]]);
        }
      }
      raw_points += sweep.points.size();
      dropped_no_pose += deskewed.dropped_no_pose;
      dropped_too_close += deskewed.dropped_too_close;
      if (deskewed.size() > 0) ++sweeps_used;
      progress.tick();
    });
    timing["accumulate_s"] = progress.finish();
  }
  const auto filter_start = std::chrono::steady_clock::now();
  const PointMap map = builder.finish();
  timing["voxel_filter_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - filter_start).count();
  writeMapPcd(config_.out_pcd, map);
  if (!config_.removed_pcd.empty())
    writeLabelledPcd(config_.removed_pcd, removed_points, removed_labels);
  timing["total_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // A damaged survey is read around: the map is built from what is readable.
  const bag::BagDamage damage = survey.damage();
  bag::logBagDamage(logger_, config_.survey_dir, damage, survey.bagStart());
  const MapBuildStats& stats = builder.stats();
  const MapBuilderParams& p = config_.builder;
  nlohmann::json report = {
      {"survey", config_.survey_dir},
      {"world_json", world_json},
      {"map_pcd", config_.out_pcd},
      {"map_size_mb", static_cast<double>(fs::file_size(config_.out_pcd)) / 1e6},
      {"sweeps_in_bag", survey.sweepCount()},
      {"sweeps_used", sweeps_used},
      {"skipped_messages", survey.stats().skipped_messages},
      {"bag_damage", bag::bagDamageJson(damage)},
      {"points_in", raw_points},
      {"points_dropped_no_pose", dropped_no_pose},
      {"points_dropped_too_close", dropped_too_close},
      {"points_accumulated", stats.points_in},
      {"points_removed_dynamic", stats.points_dynamic},
      {"points_after_interval_sampling", stats.points_sampled},
      {"points_out", stats.points_out},
      {"reference_poses",
       {{"source", survey.insSource()},
        {"poses", reference.size()},
        {"reported_position_sigma_m", survey.insPositionSigma()},
        {"reported_angle_sigma_deg", survey.insAngleSigma() / kRadPerDeg}}},
      {"refine", {{"enabled", config_.refine}}},
      {"head_calibration", head_calibration},
      {"parameters",
       {{"interval", p.interval},
        {"voxel_m", p.voxel_filter.leaf_size_m},
        {"carve_voxel_m", p.free_space.voxel_size_m},
        {"carve_end_margin_m", p.free_space.end_margin_m},
        {"carve_pass_sigmas", p.free_space.pass_sigmas},
        {"carve_noise_sigma_m", p.free_space.noise_sigma_m},
        {"carve_angular_sigma_deg", p.free_space.angular_sigma_rad / kRadPerDeg},
        {"min_free_outside_sweeps", p.dynamic.min_free_outside},
        {"outside_to_hit_ratio", p.dynamic.outside_to_hit_ratio},
        {"carve_ray_stride", p.free_space.ray_stride},
        {"min_free_sweeps", p.dynamic.min_free_sweeps},
        {"free_to_hit_ratio", p.dynamic.free_to_hit_ratio},
        {"ground_band_m", p.dynamic.ground_band_m},
        {"ground_cell_m", p.ground.cell_size_m}}},
      {"free_space",
       {{"blocks", stats.free_space.blocks},
        {"occupied_voxels", stats.free_space.occupied_voxels},
        {"rays_carved", stats.free_space.rays_carved},
        {"voxel_steps", stats.free_space.voxel_steps},
        {"block_skips", stats.free_space.block_skips},
        {"free_marks", stats.free_space.free_marks}}},
      {"timing", timing},
  };
  if (config_.refine) {
    report["refine"]["sweeps_corrected"] = refine_matched;
  }
  report["dynamic_removal"] = score ? score->toJson() : nlohmann::json();
  if (!config_.report_json.empty()) writeJson(config_.report_json, report);
  return report;
}

std::string formatSummary(const nlohmann::json& report) {
  std::string text = fmt::format(
      "map {} ({:.1f} MB): {} points from {} sweeps\n"
      "points: {} in, {} accumulated, {} removed as dynamic, {} after interval sampling, {} after "
      "the voxel filter\n",
      report.at("map_pcd").get<std::string>(), report.at("map_size_mb").get<double>(),
      report.at("points_out").get<std::size_t>(), report.at("sweeps_used").get<std::size_t>(),
      report.at("points_in").get<std::size_t>(), report.at("points_accumulated").get<std::size_t>(),
      report.at("points_removed_dynamic").get<std::size_t>(),
      report.at("points_after_interval_sampling").get<std::size_t>(),
      report.at("points_out").get<std::size_t>());
  const nlohmann::json& removal = report.at("dynamic_removal");
  if (removal.is_object()) {
    text += fmt::format(
        "dynamic removal (accumulated points): precision {:.3f}, recall {:.3f} ({} dynamic of {} "
        "points)\n",
        removal.at("precision").get<double>(), removal.at("recall").get<double>(),
        removal.at("dynamic_points").get<std::size_t>(),
        removal.at("scored_points").get<std::size_t>());
  } else {
    text += "dynamic removal: not scored (no labels or world.json)\n";
  }
  const nlohmann::json& ins = report.at("reference_poses");
  text += fmt::format("reference poses: {} ({} poses, reported {:.1f} mm / {:.3f} deg)",
                      ins.at("source").get<std::string>(), ins.at("poses").get<std::size_t>(),
                      1e3 * ins.at("reported_position_sigma_m").get<double>(),
                      ins.at("reported_angle_sigma_deg").get<double>());
  if (report.at("refine").at("enabled").get<bool>()) {
    text += fmt::format(", refined scan-to-map ({} sweeps corrected)",
                        report.at("refine").at("sweeps_corrected").get<std::size_t>());
  }
  text += "\n" + headCalibrationSummary(report.at("head_calibration"));
  const nlohmann::json& damage = report.at("bag_damage");
  if (damage.at("damaged").get<bool>()) {
    text += fmt::format(
        "survey bag damaged: {}{} messages unreadable in {} range(s), {:.3f} s; "
        "the map is built from the rest\n",
        damage.at("messages_unreadable").get<std::uint64_t>(),
        damage.at("loss_known").get<bool>() ? "" : " or more",
        damage.at("damaged_ranges").get<std::size_t>(), damage.at("damaged_span_s").get<double>());
  }
  text += fmt::format("time {:.1f} s\n", report.at("timing").at("total_s").get<double>());
  return text;
}

}  // namespace duloc::mapbuild
