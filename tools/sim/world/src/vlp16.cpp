// VLP-16 beam geometry and timing (Velodyne VLP-16 user manual, firing sequence and timing).
#include "duloc/sim/world/vlp16.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "duloc/common/angles.hpp"

namespace duloc::sim::vlp16 {
namespace {

void checkLaser(int laser_id) {
  if (laser_id < 0 || laser_id >= kLasers)
    throw std::out_of_range("vlp16: laser id " + std::to_string(laser_id) + " outside 0..15");
}

}  // namespace

double elevation(int laser_id) {
  checkLaser(laser_id);
  // Interleaved: even lasers -15, -13, ... -1 deg; odd lasers +1, +3, ... +15 deg.
  const int degrees = laser_id % 2 == 0 ? laser_id - 15 : laser_id;
  return degToRad(degrees);
}

int ringOf(int laser_id) {
  checkLaser(laser_id);
  return laser_id % 2 == 0 ? laser_id / 2 : (laser_id + 15) / 2;
}

int firingsPerSweep(double rate_hz) {
  if (!(rate_hz > 0.0)) throw std::invalid_argument("vlp16: rate_hz must be positive");
  const double period = 1.0 / rate_hz;
  const double last_laser = laserOffset(kLasers - 1);
  return static_cast<int>(std::floor((period - last_laser) / kFiringCycle)) + 1;
}

double azimuthAt(double t_s, double rate_hz) { return 2.0 * M_PI * rate_hz * t_s; }

Eigen::Vector3d directionInHead(double elevation_rad, double azimuth_rad) {
  const double c = std::cos(elevation_rad);
  // Clockwise azimuth: positive angles turn from x towards -y.
  return Eigen::Vector3d(c * std::cos(azimuth_rad), -c * std::sin(azimuth_rad),
                         std::sin(elevation_rad));
}

Eigen::Isometry3d T_lidar_head(const VehicleRig& rig, int head) {
  if (head < 0 || head > 1)
    throw std::out_of_range("vlp16: head " + std::to_string(head) + " is not 0 or 1");
  return rig.heads[static_cast<std::size_t>(head)].T_lidar_head;
}

Eigen::Vector3d beamDirectionInLidar(const VehicleRig& rig, int head, int laser_id, int firing,
                                     double rate_hz) {
  const double azimuth = azimuthAt(fireTime(laser_id, firing), rate_hz);
  return T_lidar_head(rig, head).linear() * directionInHead(elevation(laser_id), azimuth);
}

}  // namespace duloc::sim::vlp16
