// Sensor data as the core sees it, independent of where it came from (bag, simulator, DDS).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "duloc/common/time.hpp"
#include "duloc/common/trajectory.hpp"

namespace duloc {

/// One 6-axis IMU reading in the `imu` frame.
struct ImuSample {
  StampNs stamp = 0;
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();     ///< [rad/s]
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();  ///< specific force [m/s^2]
};

/// One LiDAR return in its sweep's frame, measured at `stamp + time` (motion distortion left in).
struct LidarPoint {
  float x = 0.0F;          ///< [m]
  float y = 0.0F;          ///< [m]
  float z = 0.0F;          ///< [m]
  float intensity = 0.0F;  ///< 0..255
  std::uint16_t ring =
      0;  ///< laser of its head, bottom to top; in a fused sweep head h's rings follow head h-1's
  float time = 0.0F;  ///< [s] after the sweep stamp, 0..0.1 at 10 Hz
};

/// The frame of a fused sweep, the vehicle's `base`: the estimator takes sweeps in it only.
inline constexpr const char* kFusedLidarFrame = "lidar";

/// One sweep: of one head in its own frame and clock (`lidar_front_left`, as its driver publishes
/// it), or fused from every head in `lidar` (the vehicle's `base` frame) on the IMU's clock.
/// `stamp` is the time of its first point.
struct LidarSweep {
  StampNs stamp = 0;
  std::string frame_id =
      kFusedLidarFrame;  ///< the frame the points are in (the PointCloud2 header's)
  std::vector<LidarPoint> points;
  /// Simulator only (empty otherwise): the world object id each point hit, parallel to points.
  std::vector<std::uint32_t> object_ids;
};

/// A rough start pose, as RViz's "2D Pose Estimate" or a coarse GNSS gives it.
struct InitialPose {
  StampedPose pose;  ///< T_map_imu
  Eigen::Matrix<double, 6, 6> covariance =
      Eigen::Matrix<double, 6, 6>::Identity();  ///< x y z roll pitch yaw
};

/// Ground truth of the simulator (never read by the agent).
struct GroundTruthOdom {
  StampedPose pose;                                 ///< T_map_imu
  Eigen::Vector3d v_imu = Eigen::Vector3d::Zero();  ///< linear velocity in `imu` [m/s]
  Eigen::Vector3d w_imu = Eigen::Vector3d::Zero();  ///< angular velocity in `imu` [rad/s]
};

/// A survey INS solution (/ins/odom): the pose and velocity it reports, and the pose covariance
/// it reports of itself (x y z roll pitch yaw), as an INS driver publishes nav_msgs/Odometry.
struct InsOdom {
  GroundTruthOdom
      odom;  ///< the reported T_map_imu and twist (not the truth, despite the type's name)
  Eigen::Matrix<double, 6, 6> pose_covariance = Eigen::Matrix<double, 6, 6>::Zero();
};

using SensorFrame = std::variant<ImuSample, LidarSweep, InitialPose, GroundTruthOdom>;

/// Stamp of any frame, for merging streams in time order.
inline StampNs frameStamp(const SensorFrame& frame) {
  struct Visitor {
    StampNs operator()(const ImuSample& s) const { return s.stamp; }
    StampNs operator()(const LidarSweep& s) const { return s.stamp; }
    StampNs operator()(const InitialPose& s) const { return s.pose.stamp; }
    StampNs operator()(const GroundTruthOdom& s) const { return s.pose.stamp; }
  };
  return std::visit(Visitor{}, frame);
}

/// A stream of sensor frames of one vehicle in arrival order (a bag's record time). Bags, the
/// simulator and live DDS topics implement it, so the agent does not care where frames come from.
/// A sweep arrives when it is complete: after the IMU samples up to its last point, although
/// its stamp is that of its first point.
class SensorSource {
 public:
  virtual ~SensorSource() = default;
  /// The next frame, or nullopt at the end of the stream.
  virtual std::optional<SensorFrame> next() = 0;
};

}  // namespace duloc
