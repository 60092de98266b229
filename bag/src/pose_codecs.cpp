// GroundTruthOdom and InsOdom <-> nav_msgs/msg/Odometry and InitialPose <->
// geometry_msgs/msg/PoseWithCovarianceStamped.
#include <duloc/wire/gen/ros2_msgs.h>
#include <fmt/format.h>

#include "cdr_serialization.hpp"
#include "duloc/bag/ros_codecs.hpp"
#include "duloc/bag/vehicle_topics.hpp"
#include "stamp_codec.hpp"

namespace duloc::bag {
namespace {

using Covariance6 = Eigen::Matrix<double, 6, 6>;

// ROS stores 6x6 covariances row-major; Eigen matrices are column-major by default.
std::array<double, 36> toRowMajor(const Covariance6& covariance) {
  std::array<double, 36> out{};
  for (int row = 0; row < 6; ++row) {
    for (int col = 0; col < 6; ++col) {
      out[static_cast<std::size_t>(row * 6 + col)] = covariance(row, col);
    }
  }
  return out;
}

Covariance6 fromRowMajor(const std::array<double, 36>& values) {
  Covariance6 out;
  for (int row = 0; row < 6; ++row) {
    for (int col = 0; col < 6; ++col)
      out(row, col) = values[static_cast<std::size_t>(row * 6 + col)];
  }
  return out;
}

}  // namespace

std::vector<std::uint8_t> encodeGroundTruthOdom(const GroundTruthOdom& odom) {
  return encodeInsOdom(InsOdom{odom, Covariance6::Zero()});
}

std::vector<std::uint8_t> encodeInsOdom(const InsOdom& ins) {
  const GroundTruthOdom& odom = ins.odom;
  nav_msgs::msg::Odometry msg;
  msg.header(detail::makeHeader(odom.pose.stamp, kMapFrame));
  msg.child_frame_id(kImuFrame);
  msg.pose().pose(detail::toRosPose(odom.pose));
  msg.pose().covariance(toRowMajor(ins.pose_covariance));
  auto& twist = msg.twist().twist();
  twist.linear().x(odom.v_imu.x());
  twist.linear().y(odom.v_imu.y());
  twist.linear().z(odom.v_imu.z());
  twist.angular().x(odom.w_imu.x());
  twist.angular().y(odom.w_imu.y());
  twist.angular().z(odom.w_imu.z());
  return detail::serializeCdr(msg);
}

GroundTruthOdom decodeGroundTruthOdom(ByteView cdr) { return decodeInsOdom(cdr).odom; }

InsOdom decodeInsOdom(ByteView cdr) {
  constexpr const char* kWhat = "nav_msgs/msg/Odometry";
  const auto msg = detail::deserializeCdr<nav_msgs::msg::Odometry>(cdr, kWhat);
  InsOdom ins;
  GroundTruthOdom& odom = ins.odom;
  odom.pose =
      detail::fromRosPose(msg.pose().pose(), detail::fromRosTime(msg.header().stamp()), kWhat);
  const auto& twist = msg.twist().twist();
  odom.v_imu = Eigen::Vector3d(twist.linear().x(), twist.linear().y(), twist.linear().z());
  odom.w_imu = Eigen::Vector3d(twist.angular().x(), twist.angular().y(), twist.angular().z());
  if (!odom.v_imu.allFinite() || !odom.w_imu.allFinite()) {
    throw BagError(fmt::format("{}: non-finite twist", kWhat));
  }
  ins.pose_covariance = fromRowMajor(msg.pose().covariance());
  if (!ins.pose_covariance.allFinite())
    throw BagError(fmt::format("{}: non-finite covariance", kWhat));
  return ins;
}

std::vector<std::uint8_t> encodeInitialPose(const InitialPose& pose) {
  geometry_msgs::msg::PoseWithCovarianceStamped msg;
  msg.header(detail::makeHeader(pose.pose.stamp, kMapFrame));
  msg.pose().pose(detail::toRosPose(pose.pose));
  msg.pose().covariance(toRowMajor(pose.covariance));
  return detail::serializeCdr(msg);
}

InitialPose decodeInitialPose(ByteView cdr) {
  constexpr const char* kWhat = "geometry_msgs/msg/PoseWithCovarianceStamped";
  const auto msg =
      detail::deserializeCdr<geometry_msgs::msg::PoseWithCovarianceStamped>(cdr, kWhat);
  InitialPose pose;
  pose.pose =
      detail::fromRosPose(msg.pose().pose(), detail::fromRosTime(msg.header().stamp()), kWhat);
  pose.covariance = fromRowMajor(msg.pose().covariance());
  if (!pose.covariance.allFinite()) throw BagError(fmt::format("{}: non-finite covariance", kWhat));
  return pose;
}

}  // namespace duloc::bag
