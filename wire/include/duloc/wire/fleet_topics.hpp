// Names shared by the vehicles' agents and the fleet monitor: the DDS topics of
// the fleet, their types (wire/idl/duloc/fleet.idl, wire/idl/ros2/ros2_msgs.idl) and the
// XML profile names of deploy/fastdds/duloc_profiles.xml. The QoS of each topic
// is in fleet_qos.hpp.
//
// Topics (QoS in fleet_qos.hpp; the table in docs/ARCHITECTURE.md):
//   duloc/fleet/vehicle_pose    VehiclePose     RELIABLE, VOLATILE, KEEP_LAST 4 (readers may be
//                                               BEST_EFFORT); 20 Hz per vehicle
//   duloc/fleet/vehicle_health  VehicleHealth   RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per vehicle;
//                                               1 Hz
//     (both writers: liveliness MANUAL_BY_TOPIC, 1 s lease, kept by the agent's heartbeat)
//   duloc/fleet/alerts          FleetAlert      RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per
//                                               alert_id (the monitor writes)
//   duloc/fleet/status          FleetStatus     RELIABLE, VOLATILE, KEEP_LAST 1 (the monitor, 1 Hz)
//   rt/duloc/<vehicle>/odom     nav_msgs::msg::dds_::Odometry_  ROS 2 default: RELIABLE, VOLATILE,
//                                               KEEP_LAST 10; 20 Hz
// Pose and health are written in the partition of their vehicle (vehiclePartition()).
#pragma once

#include <string>

namespace duloc::wire {

constexpr const char *kVehiclePoseTopic = "duloc/fleet/vehicle_pose";
constexpr const char *kVehicleHealthTopic = "duloc/fleet/vehicle_health";
constexpr const char *kAlertsTopic = "duloc/fleet/alerts";
constexpr const char *kStatusTopic = "duloc/fleet/status";

/// The ROS 2 topic /duloc/<vehicle_id>/odom as DDS names it (ROS 2 prefixes
/// topics with "rt").
constexpr const char *kOdomTopicPrefix = "rt/duloc/";
constexpr const char *kOdomTopicSuffix = "/odom";
/// The ROS 2 type name on the wire (what rmw_fastrtps registers for
/// nav_msgs/msg/Odometry).
constexpr const char *kOdomTypeName = "nav_msgs::msg::dds_::Odometry_";

/// "rt/duloc/IGV07/odom".
inline std::string odomTopic(const std::string &vehicle_id) {
  return kOdomTopicPrefix + vehicle_id + kOdomTopicSuffix;
}

/// The partition a vehicle writes its pose and health in: its own id. Access control grants a
/// vehicle's certificate only this partition (deploy/security/README.md), and a reader drops a
/// sample whose vehicle id is not its writer's partition (writer_partitions.hpp). The odometry
/// stays in the default partition (ROS 2 readers use no partition): its topic name holds the id.
inline std::string vehiclePartition(const std::string &vehicle_id) { return vehicle_id; }
/// The partition expression of a reader of every vehicle's pose and health. On Fast DDS 2.9 it does
/// not match the default partition (alerts, status, odometry, the map topics): read those through a
/// subscriber of their own.
constexpr const char *kAnyVehiclePartition = "*";

/// Publication rates of the agent [Hz] (of sensor time).
constexpr double kPoseRateHz = 20.0;
constexpr double kHealthRateHz = 1.0;
/// The monitor's snapshot rate [Hz].
constexpr double kStatusRateHz = 1.0;

/// Profile names in the XML file; a missing file or profile falls back to
/// built-in QoS.
namespace profile {
constexpr const char *kPoseWriter = "duloc_fleet_pose_writer";
constexpr const char *kPoseReader = "duloc_fleet_pose_reader";
constexpr const char *kHealthWriter = "duloc_fleet_health_writer";
constexpr const char *kHealthReader = "duloc_fleet_health_reader";
constexpr const char *kAlertWriter = "duloc_fleet_alert_writer";
constexpr const char *kAlertReader = "duloc_fleet_alert_reader";
constexpr const char *kStatusWriter = "duloc_fleet_status_writer";
constexpr const char *kStatusReader = "duloc_fleet_status_reader";
constexpr const char *kOdomWriter = "duloc_fleet_odom_writer";
constexpr const char *kOdomReader = "duloc_fleet_odom_reader";
}  // namespace profile

}  // namespace duloc::wire
