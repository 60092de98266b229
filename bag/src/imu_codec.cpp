// ImuSample <-> sensor_msgs/msg/Imu.
#include <duloc/wire/gen/ros2_msgs.h>
#include <fmt/format.h>

#include "cdr_serialization.hpp"
#include "duloc/bag/ros_codecs.hpp"
#include "duloc/bag/vehicle_topics.hpp"
#include "stamp_codec.hpp"

namespace duloc::bag {
namespace {

geometry_msgs::msg::Vector3 toRosVector(const Eigen::Vector3d& v) {
  geometry_msgs::msg::Vector3 out;
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
  return out;
}

Eigen::Vector3d fromRosVector(const geometry_msgs::msg::Vector3& v) {
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

}  // namespace

std::vector<std::uint8_t> encodeImu(const ImuSample& sample) {
  sensor_msgs::msg::Imu imu;
  imu.header(detail::makeHeader(sample.stamp, kImuFrame));
  // A 6-axis IMU has no orientation: REP-145 marks that with covariance[0] = -1.
  imu.orientation().w(1.0);
  imu.orientation_covariance()[0] = -1.0;
  imu.angular_velocity(toRosVector(sample.angular_velocity));
  imu.linear_acceleration(toRosVector(sample.linear_acceleration));
  return detail::serializeCdr(imu);
}

ImuSample decodeImu(ByteView cdr) {
  constexpr const char* kWhat = "sensor_msgs/msg/Imu";
  const auto imu = detail::deserializeCdr<sensor_msgs::msg::Imu>(cdr, kWhat);
  ImuSample sample;
  sample.stamp = detail::fromRosTime(imu.header().stamp());
  sample.angular_velocity = fromRosVector(imu.angular_velocity());
  sample.linear_acceleration = fromRosVector(imu.linear_acceleration());
  if (!sample.angular_velocity.allFinite() || !sample.linear_acceleration.allFinite()) {
    throw BagError(fmt::format("{}: non-finite angular velocity or linear acceleration", kWhat));
  }
  // Beyond any IMU's range (gyros stop near 70 rad/s, accelerometers near 4000 m/s^2): garbage.
  constexpr double kMaxRateRadS = 1.0e3;
  constexpr double kMaxAccelerationMS2 = 1.0e4;
  if (sample.angular_velocity.cwiseAbs().maxCoeff() > kMaxRateRadS ||
      sample.linear_acceleration.cwiseAbs().maxCoeff() > kMaxAccelerationMS2) {
    throw BagError(
        fmt::format("{}: angular velocity or linear acceleration beyond any IMU's range "
                    "({} rad/s, {} m/s^2): not a measurement",
                    kWhat, kMaxRateRadS, kMaxAccelerationMS2));
  }
  return sample;
}

}  // namespace duloc::bag
