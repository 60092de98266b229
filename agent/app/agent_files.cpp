// duloc-agent's configuration files (see agent_files.hpp).
#include "agent_files.hpp"

#include "duloc/config/config_files.hpp"
#include "duloc/config/estimator_config.hpp"
#include "duloc/config/vehicle_config.hpp"

namespace duloc::agent_app {

VehicleCalibration readCalibrationFile(const std::string& given, const std::string& bag_dir,
                                       const Logger& logger) {
  const std::string path = config::vehicleCalibrationPath(given, bag_dir, "--config");
  VehicleCalibration calibration = config::readVehicleCalibration(path);
  logger.info("calibration {}: vehicle '{}', {} LiDAR heads, IMU at {:.0f} Hz", path,
              calibration.vehicle_id, calibration.heads.size(), calibration.imu.rate_hz);
  return calibration;
}

core::EstimatorParams readEstimatorFile(const std::string& path, const Logger& logger) {
  if (path.empty()) {
    logger.info("estimator settings: the built-in defaults (no --estimator-config)");
    return core::EstimatorParams{};
  }
  core::EstimatorParams params = config::readEstimatorParams(path);
  logger.info("estimator settings {}", path);
  return params;
}

}  // namespace duloc::agent_app
