// Which configuration files a program uses: the one named on its command line, else the one beside
// its data (a bag directory holds the vehicle.yaml of the vehicle that recorded it).
#pragma once

#include <string>

#include "duloc/config/config_error.hpp"

namespace duloc::config {

inline constexpr const char* kVehicleFileName = "vehicle.yaml";

/// `given` when not empty, else `data_dir`/vehicle.yaml when it exists. Throws ConfigError with
/// what to pass when there is neither (`flag` is the program's option, e.g. "--config").
std::string vehicleCalibrationPath(const std::string& given, const std::string& data_dir,
                                   const std::string& flag);

}  // namespace duloc::config
