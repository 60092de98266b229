// builtin_interfaces/Time, std_msgs/Header and pose pieces shared by every codec.
#pragma once

#include <duloc/wire/gen/ros2_msgs.h>

#include <string>

#include "duloc/common/time.hpp"
#include "duloc/common/trajectory.hpp"

namespace duloc::bag::detail {

/// Floors to whole seconds so that nanosec stays in [0, 1e9) for negative stamps too, as
/// rclcpp::Time does. Throws BagError if the seconds do not fit the message's int32.
builtin_interfaces::msg::Time toRosTime(StampNs stamp);
StampNs fromRosTime(const builtin_interfaces::msg::Time& time);

std_msgs::msg::Header makeHeader(StampNs stamp, const std::string& frame_id);

geometry_msgs::msg::Pose toRosPose(const StampedPose& pose);
/// Throws BagError naming `type` for non-finite values or a quaternion far from unit length;
/// normalizes the quaternion otherwise.
StampedPose fromRosPose(const geometry_msgs::msg::Pose& pose, StampNs stamp, const char* type);

}  // namespace duloc::bag::detail
