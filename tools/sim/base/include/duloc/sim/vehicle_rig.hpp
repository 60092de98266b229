// The IGV and its sensors: body size, the two LiDAR heads, the IMU, and their noise.
// Frames (docs/ARCHITECTURE.md): `lidar` = body centre, x forward, y left, z up, its origin
// `lidar_height` above the ground contact; heads at T_lidar_head; IMU at T_lidar_imu.
#pragma once

#include <Eigen/Geometry>
#include <array>

namespace duloc::sim {

struct VehicleBody {
  double length = 15.0;        ///< [m]
  double width = 3.0;          ///< [m]
  double height = 1.7;         ///< [m], ground to top
  double lidar_height = 0.85;  ///< origin of the `lidar` frame above the ground [m]
};

/// A head's full pose in the body (`lidar`) frame: its azimuth zero is the head's x axis.
struct LidarHeadMount {
  Eigen::Isometry3d T_lidar_head = Eigen::Isometry3d::Identity();

  /// The drawing's mount: at `p_lidar_head` [m], turned by `yaw` [rad] about the body's z axis.
  static LidarHeadMount fromDrawing(const Eigen::Vector3d& p_lidar_head, double yaw) {
    LidarHeadMount mount;
    mount.T_lidar_head.translation() = p_lidar_head;
    mount.T_lidar_head.linear() =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return mount;
  }
};

struct ImuNoise {
  // Automotive MEMS grade (e.g. Bosch SMI230 / ADIS16465-class) continuous-time densities.
  double gyro_noise_density = 1.0e-3;        ///< [rad/s/sqrt(Hz)]  (~0.06 deg/s/sqrt(Hz))
  double accel_noise_density = 1.5e-2;       ///< [m/s^2/sqrt(Hz)]  (~150 ug/sqrt(Hz))
  double gyro_bias_random_walk = 2.0e-5;     ///< [rad/s^2/sqrt(Hz)]
  double accel_bias_random_walk = 4.0e-4;    ///< [m/s^3/sqrt(Hz)]
  double gyro_initial_bias_sigma = 2.0e-3;   ///< [rad/s]
  double accel_initial_bias_sigma = 5.0e-2;  ///< [m/s^2]
  double gyro_range = 8.7;                   ///< saturation [rad/s] (500 deg/s)
  double accel_range = 78.5;                 ///< saturation [m/s^2] (8 g)
  double rate_hz = 100.0;                    ///< [Hz]
};

struct LidarNoise {
  double range_sigma = 0.02;  ///< [m], VLP-16 class (spec: +-3 cm)
  double min_range = 0.5;     ///< [m]
  double max_range = 100.0;   ///< [m]
};

struct VehicleRig {
  VehicleBody body;
  /// The drawing's (nominal) mounts. A true rig (drawTrueRig) differs from them within tolerance.
  std::array<LidarHeadMount, 2> heads{{
      LidarHeadMount::fromDrawing(Eigen::Vector3d(7.2, 1.3, 1.05), M_PI / 4.0),  // lidar_front_left
      LidarHeadMount::fromDrawing(Eigen::Vector3d(-7.2, -1.3, 1.05),
                                  -3.0 * M_PI / 4.0),  // lidar_rear_right
  }};
  /// IMU pose in the body (lidar) frame: the drawing's value in a nominal rig, the vehicle's own
  /// in a true rig (drawTrueRig, duloc/sim/true_rig.hpp).
  Eigen::Isometry3d T_lidar_imu = Eigen::Isometry3d(Eigen::Translation3d(0.6, -0.2, -0.35));
  ImuNoise imu;
  LidarNoise lidar;
};

}  // namespace duloc::sim
