// A small survey for the head-calibration tests: a ray-cast yard (ground and container-like
// boxes), a vehicle with the real rig's two heads driving four lanes (both ways along x and
// along y), heads sensing at their true mounts, sweeps fused with the nominal ones, and an exact
// INS. Everything the calibration sees, with the truth beside it.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "duloc/common/sensor_data.hpp"
#include "duloc/common/trajectory.hpp"
#include "duloc/common/vehicle_calibration.hpp"
#include "duloc/mapbuild/mount_correction.hpp"

namespace duloc::mapbuild::testing {

struct SyntheticSurvey {
  VehicleCalibration nominal;           ///< what vehicle.yaml says
  std::vector<MountCorrection> errors;  ///< per head: true mount = nominal * error
  Trajectory T_map_imu;                 ///< exact INS, one pose per sweep
  std::vector<LidarSweep> sweeps;       ///< fused in `base` with the nominal mounts
};

/// `errors`: one per head (front_left, rear_right); `sweep_spacing_m` along each lane.
SyntheticSurvey makeSyntheticSurvey(const std::vector<MountCorrection>& errors,
                                    double sweep_spacing_m = 2.0);

}  // namespace duloc::mapbuild::testing
