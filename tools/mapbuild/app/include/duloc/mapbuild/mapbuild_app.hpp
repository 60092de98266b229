// The duloc-mapbuild role: survey bag in, map.pcd and a report out. main() fills the config
// from the command line and calls run().
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>

#include "duloc/common/angles.hpp"
#include "duloc/common/logger.hpp"
#include "duloc/common/vehicle_calibration.hpp"
#include "duloc/mapbuild/deskew.hpp"
#include "duloc/mapbuild/head_calibration_stage.hpp"
#include "duloc/mapbuild/map_builder.hpp"
#include "duloc/mapbuild/scan_refiner.hpp"
#include "duloc/mapbuild/survey_reader.hpp"

namespace duloc::mapbuild {

struct MapBuildConfig {
  std::string survey_dir;   ///< the survey bag directory (DIR/survey)
  std::string out_pcd;      ///< the map to write
  std::string world_json;   ///< labels for scoring; "" : <survey_dir>/../world.json when it exists
  std::string report_json;  ///< "" : no JSON report file
  std::string removed_pcd;  ///< "" : none; else the removed points with their object id as `label`
  bool refine = false;      ///< scan-to-map refinement of every sweep before mapping
  RefineParams refine_params;  ///< the priors are replaced by the INS's reported sigmas
  DeskewParams deskew;         ///< head positions: the calibration's (applyCalibration)
  Eigen::Isometry3d T_lidar_imu =
      Eigen::Isometry3d::Identity();  ///< the IMU in the fused `lidar` (base) frame
  MapBuilderParams builder;
  VehicleCalibration
      calibration;  ///< the survey vehicle's (applyCalibration): its heads' topics are fused
  HeadCalibrationStageParams
      head_calibration;         ///< the heads' mounts calibrated from the survey first (enabled)
  std::string calibration_out;  ///< "" : none; else the calibration with the calibrated T_base_head
                                ///< (vehicle.yaml)
};

/// The survey vehicle's calibration (vehicle.yaml) into `config`: head positions from T_base_head
/// (the fused sweep's `lidar` frame is `base`), rings per head, T_lidar_imu = T_base_imu. Throws
/// std::invalid_argument if the heads' ring counts differ (the fused rings could not be split).
void applyCalibration(MapBuildConfig& config, const VehicleCalibration& calibration);

class MapBuildApp {
 public:
  MapBuildApp(MapBuildConfig config, Logger logger = {});
  /// Builds and writes the map; returns the report (also written to report_json if set).
  /// Throws SurveyError or std::runtime_error naming the file at fault.
  nlohmann::json run();

 private:
  /// The head calibration stage; on success the later passes use the calibrated mounts.
  /// Returns the report's `head_calibration`.
  nlohmann::json calibrateHeadMounts(SurveyReader& survey, nlohmann::json& timing);

  MapBuildConfig config_;
  Logger logger_;
};

/// The human summary of a report, a few lines for stdout.
std::string formatSummary(const nlohmann::json& report);

}  // namespace duloc::mapbuild
