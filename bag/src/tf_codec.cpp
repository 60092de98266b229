// StampedTransform list <-> tf2_msgs/msg/TFMessage.
#include <duloc/wire/gen/ros2_msgs.h>
#include <fmt/format.h>

#include "cdr_serialization.hpp"
#include "duloc/bag/bag_error.hpp"
#include "duloc/bag/ros_codecs.hpp"
#include "stamp_codec.hpp"

namespace duloc::bag {

std::vector<std::uint8_t> encodeTfMessage(const std::vector<StampedTransform>& transforms) {
  tf2_msgs::msg::TFMessage msg;
  for (const StampedTransform& in : transforms) {
    geometry_msgs::msg::TransformStamped out;
    out.header(detail::makeHeader(in.stamp, in.parent_frame));
    out.child_frame_id(in.child_frame);
    const geometry_msgs::msg::Pose pose =
        detail::toRosPose(StampedPose::fromTransform(in.stamp, in.T_parent_child));
    out.transform().translation().x(pose.position().x());
    out.transform().translation().y(pose.position().y());
    out.transform().translation().z(pose.position().z());
    out.transform().rotation(pose.orientation());
    msg.transforms().push_back(std::move(out));
  }
  return detail::serializeCdr(msg);
}

std::vector<StampedTransform> decodeTfMessage(ByteView cdr) {
  constexpr const char* kWhat = "tf2_msgs/msg/TFMessage";
  const auto msg = detail::deserializeCdr<tf2_msgs::msg::TFMessage>(cdr, kWhat);
  std::vector<StampedTransform> out;
  out.reserve(msg.transforms().size());
  for (const geometry_msgs::msg::TransformStamped& in : msg.transforms()) {
    StampedTransform transform;
    transform.stamp = detail::fromRosTime(in.header().stamp());
    transform.parent_frame = in.header().frame_id();
    transform.child_frame = in.child_frame_id();
    geometry_msgs::msg::Pose pose;
    pose.position().x(in.transform().translation().x());
    pose.position().y(in.transform().translation().y());
    pose.position().z(in.transform().translation().z());
    pose.orientation(in.transform().rotation());
    const std::string what =
        fmt::format("{} ({} -> {})", kWhat, transform.parent_frame, transform.child_frame);
    transform.T_parent_child = detail::fromRosPose(pose, transform.stamp, what.c_str()).transform();
    out.push_back(std::move(transform));
  }
  return out;
}

}  // namespace duloc::bag
