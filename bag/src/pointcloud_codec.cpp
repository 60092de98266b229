// LidarSweep <-> sensor_msgs/msg/PointCloud2 (points and the simulator's per-point labels).
#include <fmt/format.h>
#include <ros2_msgs.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "cdr_serialization.hpp"
#include "duloc/bag/bag_error.hpp"
#include "duloc/bag/ros_codecs.hpp"
#include "duloc/bag/vehicle_topics.hpp"
#include "point_field_reader.hpp"
#include "stamp_codec.hpp"

namespace duloc::bag {
namespace {

using detail::FieldReader;
using detail::pointAt;

constexpr std::uint32_t kPointStep = 24;
constexpr std::uint32_t kOffsetX = 0, kOffsetY = 4, kOffsetZ = 8, kOffsetIntensity = 12,
                        kOffsetRing = 16, kOffsetTime = 20;

sensor_msgs::msg::PointField pointField(const char* name, std::uint32_t offset,
                                        std::uint8_t datatype) {
  sensor_msgs::msg::PointField field;
  field.name(name);
  field.offset(offset);
  field.datatype(datatype);
  field.count(1);
  return field;
}

/// A one-row cloud of `count` points of `point_step` bytes with `fields`.
sensor_msgs::msg::PointCloud2 makeCloud(StampNs stamp, std::size_t count, std::uint32_t point_step,
                                        std::vector<sensor_msgs::msg::PointField> fields) {
  if (count * point_step > std::numeric_limits<std::uint32_t>::max()) {
    throw BagError(fmt::format("PointCloud2: {} points do not fit one uint32 row", count));
  }
  sensor_msgs::msg::PointCloud2 cloud;
  cloud.header(detail::makeHeader(stamp, kLidarFrame));
  cloud.height(1);
  cloud.width(static_cast<std::uint32_t>(count));
  cloud.fields(std::move(fields));
  cloud.is_bigendian(detail::hostIsBigEndian());
  cloud.point_step(point_step);
  cloud.row_step(static_cast<std::uint32_t>(count * point_step));
  return cloud;
}

bool isFinite(const LidarPoint& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.time);
}

std::uint16_t toRing(double value) {
  if (!(value >= 0.0)) return 0;  // also NaN
  return static_cast<std::uint16_t>(std::min(value, 65535.0));
}

FieldReader requireField(const sensor_msgs::msg::PointCloud2& cloud, const char* name,
                         const char* what) {
  auto field = FieldReader::find(cloud, name, what);
  if (!field) throw BagError(fmt::format("{}: no '{}' field", what, name));
  return *field;
}

}  // namespace

std::vector<std::uint8_t> encodeLidarSweep(const LidarSweep& sweep) {
  using detail::kFloat32;
  sensor_msgs::msg::PointCloud2 cloud =
      makeCloud(sweep.stamp, sweep.points.size(), kPointStep,
                {pointField("x", kOffsetX, kFloat32), pointField("y", kOffsetY, kFloat32),
                 pointField("z", kOffsetZ, kFloat32),
                 pointField("intensity", kOffsetIntensity, kFloat32),
                 pointField("ring", kOffsetRing, detail::kUint16),
                 pointField("time", kOffsetTime, kFloat32)});
  std::vector<std::uint8_t> data(sweep.points.size() * kPointStep, 0);
  bool dense = true;
  std::uint8_t* out = data.data();
  for (const LidarPoint& p : sweep.points) {
    std::memcpy(out + kOffsetX, &p.x, 4);
    std::memcpy(out + kOffsetY, &p.y, 4);
    std::memcpy(out + kOffsetZ, &p.z, 4);
    std::memcpy(out + kOffsetIntensity, &p.intensity, 4);
    std::memcpy(out + kOffsetRing, &p.ring, 2);
    std::memcpy(out + kOffsetTime, &p.time, 4);
    dense = dense && isFinite(p);
    out += kPointStep;
  }
  cloud.data(std::move(data));
  cloud.is_dense(dense);
  return detail::serializeCdr(cloud);
}

DecodedSweep decodeLidarSweep(ByteView cdr) {
  constexpr const char* kWhat = "sensor_msgs/msg/PointCloud2";
  const auto cloud = detail::deserializeCdr<sensor_msgs::msg::PointCloud2>(cdr, kWhat);
  detail::checkCloudGeometry(cloud, kWhat);
  const FieldReader x = requireField(cloud, "x", kWhat);
  const FieldReader y = requireField(cloud, "y", kWhat);
  const FieldReader z = requireField(cloud, "z", kWhat);
  const auto intensity = FieldReader::find(cloud, "intensity", kWhat);
  const auto ring = FieldReader::find(cloud, "ring", kWhat);
  const auto time = FieldReader::find(cloud, "time", kWhat);
  DecodedSweep result;
  result.sweep.stamp = detail::fromRosTime(cloud.header().stamp());
  result.sweep.points.reserve(static_cast<std::size_t>(cloud.width()) * cloud.height());
  for (std::uint32_t row = 0; row < cloud.height(); ++row) {
    for (std::uint32_t column = 0; column < cloud.width(); ++column) {
      const std::uint8_t* point = pointAt(cloud, row, column);
      LidarPoint p;
      p.x = static_cast<float>(x.read(point));
      p.y = static_cast<float>(y.read(point));
      p.z = static_cast<float>(z.read(point));
      p.time = time ? static_cast<float>(time->read(point)) : 0.0F;
      if (!isFinite(p)) {
        ++result.dropped_points;
        continue;
      }
      p.intensity = intensity ? static_cast<float>(intensity->read(point)) : 0.0F;
      p.ring = ring ? toRing(ring->read(point)) : std::uint16_t{0};
      result.sweep.points.push_back(p);
    }
  }
  return result;
}

std::vector<std::uint8_t> encodePointLabels(const LidarSweep& sweep) {
  if (sweep.object_ids.size() != sweep.points.size()) {
    throw BagError(fmt::format("point labels: {} object ids for {} points",
                               sweep.object_ids.size(), sweep.points.size()));
  }
  sensor_msgs::msg::PointCloud2 cloud = makeCloud(sweep.stamp, sweep.object_ids.size(), 4,
                                                  {pointField("object_id", 0, detail::kUint32)});
  std::vector<std::uint8_t> data(sweep.object_ids.size() * 4);
  if (!data.empty()) std::memcpy(data.data(), sweep.object_ids.data(), data.size());
  cloud.data(std::move(data));
  cloud.is_dense(true);
  return detail::serializeCdr(cloud);
}

PointLabels decodePointLabels(ByteView cdr) {
  constexpr const char* kWhat = "sensor_msgs/msg/PointCloud2 (point labels)";
  const auto cloud = detail::deserializeCdr<sensor_msgs::msg::PointCloud2>(cdr, kWhat);
  detail::checkCloudGeometry(cloud, kWhat);
  const FieldReader id = requireField(cloud, "object_id", kWhat);
  if (!id.isIntegral()) throw BagError(fmt::format("{}: 'object_id' is not an integer", kWhat));
  PointLabels labels;
  labels.stamp = detail::fromRosTime(cloud.header().stamp());
  labels.object_ids.reserve(static_cast<std::size_t>(cloud.width()) * cloud.height());
  for (std::uint32_t row = 0; row < cloud.height(); ++row) {
    for (std::uint32_t column = 0; column < cloud.width(); ++column) {
      const double value = id.read(pointAt(cloud, row, column));
      labels.object_ids.push_back(static_cast<std::uint32_t>(static_cast<std::int64_t>(value)));
    }
  }
  return labels;
}

}  // namespace duloc::bag
