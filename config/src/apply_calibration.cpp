// Calibration into estimator settings (see apply_calibration.hpp).
#include "duloc/config/apply_calibration.hpp"

#include <cmath>

namespace duloc::config {

void applyCalibration(core::EstimatorParams& params, const VehicleCalibration& calibration) {
  params.T_imu_lidar = calibration.T_imu_base();
  const ImuCalibration& imu = calibration.imu;
  // The IMU is a discrete measurement (eqs. (8)-(12)): a white-noise density N [unit/sqrt(Hz)]
  // read at rate f gives readings of std sigma = N sqrt(f) (the sample averages the noise over
  // dt = 1/f: variance N^2 / dt). Example: 1e-3 rad/s/sqrt(Hz) at 100 Hz is 0.01 rad/s per reading.
  const double sqrt_rate = std::sqrt(imu.rate_hz);
  params.imu.gyro_noise = imu.gyro_noise_density * sqrt_rate;
  params.imu.accel_noise = imu.accel_noise_density * sqrt_rate;
  // The biases are states driven by continuous-time random walks (eq. (2)); propagate()
  // discretises the density itself (variance n^2 dt per step), so the datasheet's random-walk
  // density [rad/s^2/sqrt(Hz), m/s^3/sqrt(Hz)] is the process density unchanged.
  params.process.gyro_bias_walk = imu.gyro_bias_random_walk;
  params.process.accel_bias_walk = imu.accel_bias_random_walk;
  // Which rings of the fused sweep are whose (HeadFusion's order), with the nominal mounts the
  // filter's head calibration starts from.
  params.heads.clear();
  int first_ring = 0;
  for (const LidarHeadCalibration& head : calibration.heads) {
    core::HeadMount mount;
    mount.first_ring = static_cast<std::uint16_t>(first_ring);
    mount.rings = static_cast<std::uint16_t>(head.rings);
    mount.T_base_head = head.T_base_head;
    params.heads.push_back(mount);
    first_ring += head.rings;
  }
}

}  // namespace duloc::config
