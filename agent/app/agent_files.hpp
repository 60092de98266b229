// The configuration files of duloc-agent: vehicle.yaml (--config, else the one in the bag
// directory) and estimator.yaml (--estimator-config, else the built-in defaults), logged.
#pragma once

#include <string>

#include "duloc/common/logger.hpp"
#include "duloc/common/vehicle_calibration.hpp"
#include "duloc/core/estimator_params.hpp"

namespace duloc::agent_app {

/// `given`, else `bag_dir`/vehicle.yaml; throws config::ConfigError saying what to pass.
VehicleCalibration readCalibrationFile(const std::string& given, const std::string& bag_dir,
                                       const Logger& logger);

/// estimator.yaml at `path`, or the built-in defaults when it is empty.
core::EstimatorParams readEstimatorFile(const std::string& path, const Logger& logger);

}  // namespace duloc::agent_app
