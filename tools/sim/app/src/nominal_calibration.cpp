// The simulated IGV's nominal calibration (see nominal_calibration.hpp).
#include "duloc/sim/nominal_calibration.hpp"

#include "duloc/sim/world/vlp16.hpp"

namespace duloc::sim {

VehicleCalibration nominalCalibration(const VehicleRig& nominal_rig,
                                      const std::string& vehicle_id) {
  VehicleCalibration calibration;
  calibration.vehicle_id = vehicle_id;
  calibration.base_frame = "base";  // the simulator's `lidar` (body) frame
  const char* names[] = {"front_left", "rear_right"};
  for (int head = 0; head < 2; ++head) {
    LidarHeadCalibration h;
    h.name = names[head];
    h.frame_id = "lidar_" + h.name;
    h.topic = "/lidar/" + h.name + "/points";
    h.model = "VLP-16";
    h.rings = vlp16::kLasers;
    h.T_base_head = vlp16::T_lidar_head(nominal_rig, head);
    h.time_offset_s = 0.0;
    calibration.heads.push_back(h);
  }
  ImuCalibration& imu = calibration.imu;
  imu.frame_id = "imu";
  imu.topic = "/imu/data";
  imu.T_base_imu = nominal_rig.T_lidar_imu;
  imu.rate_hz = nominal_rig.imu.rate_hz;
  imu.gyro_noise_density = nominal_rig.imu.gyro_noise_density;
  imu.accel_noise_density = nominal_rig.imu.accel_noise_density;
  imu.gyro_bias_random_walk = nominal_rig.imu.gyro_bias_random_walk;
  imu.accel_bias_random_walk = nominal_rig.imu.accel_bias_random_walk;
  return calibration;
}

}  // namespace duloc::sim
