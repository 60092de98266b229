// The topics and frames of a vehicle bag (CONVENTIONS.md, "Files and formats").
#pragma once

namespace duloc::bag {

inline constexpr const char* kLidarTopic = "/lidar/points";
inline constexpr const char* kImuTopic = "/imu/data";
inline constexpr const char* kInitialPoseTopic = "/initialpose";
inline constexpr const char* kGroundTruthOdomTopic = "/ground_truth/odom";
inline constexpr const char* kPointLabelsTopic = "/ground_truth/point_labels";

inline constexpr const char* kPointCloud2Type = "sensor_msgs/msg/PointCloud2";
inline constexpr const char* kImuType = "sensor_msgs/msg/Imu";
inline constexpr const char* kOdometryType = "nav_msgs/msg/Odometry";
inline constexpr const char* kPoseWithCovarianceStampedType =
    "geometry_msgs/msg/PoseWithCovarianceStamped";

inline constexpr const char* kMapFrame = "map";
inline constexpr const char* kImuFrame = "imu";
inline constexpr const char* kLidarFrame = "lidar";

}  // namespace duloc::bag
