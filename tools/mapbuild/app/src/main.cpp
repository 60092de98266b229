// duloc-mapbuild: builds the prior map (binary PCD, `map` frame) from a survey bag.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "duloc/common/logger.hpp"
#include "duloc/config/config_files.hpp"
#include "duloc/config/vehicle_config.hpp"
#include "duloc/mapbuild/mapbuild_app.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "duloc-mapbuild: the prior map from a survey bag: reference poses from the survey's RTK-INS "
      "(/ins/odom), "
      "the survey vehicle's head mounts self-calibrated, motion compensation, dynamic-object "
      "removal by free-space carving, interval sampling, voxel filter"};
  duloc::mapbuild::MapBuildConfig config;
  std::string calibration_file;
  duloc::mapbuild::MapBuilderParams& builder = config.builder;
  double carve_angle_deg = builder.free_space.angular_sigma_rad / duloc::kRadPerDeg;
  duloc::mapbuild::HeadCalibrationStageParams& calibrate = config.head_calibration;
  double calibrate_prior_deg = calibrate.solver.prior_rotation_sigma_rad / duloc::kRadPerDeg;
  bool no_calibrate = false;
  bool rotation_only = false;
  std::string log_level = "info";
  app.add_option("--survey", config.survey_dir,
                 "survey bag directory (DIR/survey of duloc-sim survey)")
      ->required();
  app.add_option("--out", config.out_pcd, "map to write (binary PCD, x y z intensity, map frame)")
      ->required();
  app.add_option("--config", calibration_file,
                 "vehicle.yaml: the survey vehicle's calibration [default: vehicle.yaml in the "
                 "--survey directory]");
  app.add_option("--world", config.world_json,
                 "world.json for scoring the removal [default: next to the survey]");
  app.add_option("--report", config.report_json, "write the report as JSON");
  app.add_option("--removed-out", config.removed_pcd,
                 "write the removed points as PCD with their simulator object id as label");
  app.add_option("--voxel", builder.voxel_filter.leaf_size_m, "voxel filter leaf [m]")
      ->capture_default_str();
  app.add_option("--interval", builder.interval,
                 "interval sampling: keep every k-th point of a sweep")
      ->capture_default_str();
  app.add_flag(
      "--refine", config.refine,
      "scan-to-map refinement of each sweep (point-to-plane, prior: the INS's reported sigmas)");
  app.add_option("--carve-voxel", builder.free_space.voxel_size_m, "free-space evidence voxel [m]")
      ->capture_default_str();
  app.add_option("--carve-margin", builder.free_space.end_margin_m, "uncarved end of each ray [m]")
      ->capture_default_str();
  app.add_option("--carve-sigmas", builder.free_space.pass_sigmas,
                 "a ray frees a voxel if it passes within this Mahalanobis distance of its hits")
      ->capture_default_str();
  app.add_option("--carve-noise", builder.free_space.noise_sigma_m,
                 "noise added to the hits' spread [m]")
      ->capture_default_str();
  app.add_option("--carve-angle-deg", carve_angle_deg,
                 "lateral ray uncertainty per metre travelled [deg]")
      ->capture_default_str();
  app.add_option("--carve-stride", builder.free_space.ray_stride, "carve with every n-th ray")
      ->capture_default_str();
  app.add_option("--min-free-sweeps", builder.dynamic.min_free_sweeps,
                 "free sweeps needed to remove a point")
      ->capture_default_str();
  app.add_option("--free-hit-ratio", builder.dynamic.free_to_hit_ratio,
                 "dynamic when free >= ratio x hit sweeps")
      ->capture_default_str();
  app.add_option("--min-free-outside", builder.dynamic.min_free_outside,
                 "or: free sweeps before the first / after the last hit needed to remove a point")
      ->capture_default_str();
  app.add_option("--ground-band", builder.dynamic.ground_band_m,
                 "points this close above the ground are kept [m]")
      ->capture_default_str();
  app.add_flag("--no-calibrate-heads", no_calibrate,
               "build with the nominal head mounts of --config (skip the heads' self-calibration)");
  app.add_option("--calibration-out", config.calibration_out,
                 "write the survey vehicle's vehicle.yaml with the calibrated T_base_head");
  app.add_flag("--calibrate-rotation-only", rotation_only,
               "calibrate the heads' rotations only (translations nominal)");
  app.add_option("--calibrate-samples", calibrate.max_samples,
                 "head calibration: points sampled from the survey")
      ->capture_default_str();
  app.add_option("--calibrate-iterations", calibrate.solver.max_iterations,
                 "head calibration: Gauss-Newton iterations")
      ->capture_default_str();
  app.add_option("--calibrate-voxel", calibrate.solver.planes.voxel_m,
                 "head calibration: plane voxel [m]")
      ->capture_default_str();
  app.add_option("--calibrate-prior-deg", calibrate_prior_deg,
                 "head calibration: prior sigma of a head's rotation [deg]")
      ->capture_default_str();
  app.add_option("--calibrate-prior-m", calibrate.solver.prior_translation_sigma_m,
                 "head calibration: prior sigma of a head's translation [m]")
      ->capture_default_str();
  app.add_option("--calibrate-kernel", calibrate.solver.planes.cauchy_m,
                 "head calibration: final Cauchy kernel width [m]")
      ->capture_default_str();
  app.add_option(
         "--calibrate-initial-kernel", calibrate.solver.initial_cauchy_m,
         "head calibration: Cauchy kernel width of the first iteration, halved each iteration [m]")
      ->capture_default_str();
  app.add_option("--calibrate-jackknife", calibrate.solver.jackknife_blocks,
                 "head calibration: survey blocks for the jackknife sigmas (0: formal sigmas only)")
      ->capture_default_str();
  app.add_option("--log-level", log_level, "debug, info, warn or error")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    builder.free_space.angular_sigma_rad = carve_angle_deg * duloc::kRadPerDeg;
    calibrate.enabled = !no_calibrate;
    calibrate.solver.estimate_translation = !rotation_only;
    calibrate.solver.prior_rotation_sigma_rad = calibrate_prior_deg * duloc::kRadPerDeg;
    const duloc::Logger logger(duloc::makeStderrSink(), "duloc-mapbuild",
                               duloc::parseLogLevel(log_level));
    if (!std::filesystem::is_directory(
            config.survey_dir)) {  // the survey first: its vehicle.yaml is in it
      throw std::runtime_error("survey directory '" + config.survey_dir + "' does not exist");
    }
    const std::string calibration_path =
        duloc::config::vehicleCalibrationPath(calibration_file, config.survey_dir, "--config");
    duloc::mapbuild::applyCalibration(config,
                                      duloc::config::readVehicleCalibration(calibration_path));
    logger.info("calibration {}", calibration_path);
    duloc::mapbuild::MapBuildApp role(config, logger);
    std::cout << duloc::mapbuild::formatSummary(role.run()) << std::flush;
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "duloc-mapbuild: " << error.what() << '\n';
    return 1;
  }
}
