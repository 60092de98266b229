// Where the configuration files come from (see config_files.hpp).
#include "duloc/config/config_files.hpp"

#include <filesystem>

namespace duloc::config {

std::string vehicleCalibrationPath(const std::string& given, const std::string& data_dir,
                                   const std::string& flag) {
  if (!given.empty()) return given;
  const std::filesystem::path beside = std::filesystem::path(data_dir) / kVehicleFileName;
  if (!data_dir.empty() && std::filesystem::exists(beside)) return beside.string();
  throw ConfigError("no vehicle calibration: pass " + flag +
                    " vehicle.yaml (the vehicle's mounts and IMU noise, " +
                    "see deploy/config/vehicle.yaml), or put it in the data directory as " +
                    beside.string());
}

}  // namespace duloc::config
