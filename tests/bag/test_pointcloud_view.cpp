// The in-place PointCloud2 parser against Fast CDR's whole-message deserialization (every
// truncation, every corrupted byte, both CDR byte orders), and the whole-point copy of our
// own layout against the field-by-field conversion of other layouts.
#include <duloc/wire/gen/ros2_msgs.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "bag_test_support.hpp"
#include "cdr_serialization.hpp"
#include "duloc/bag/bag_error.hpp"
#include "duloc/bag/ros_codecs.hpp"
#include "pointcloud_view.hpp"

namespace duloc::bag {
namespace {

using test::put;

constexpr std::uint8_t kUint16 = 4, kUint32 = 6, kFloat32 = 7;
constexpr const char* kWhat = "sensor_msgs/msg/PointCloud2";

/// The error message, or nullopt when the bytes parse.
template <typename Parse>
std::optional<std::string> errorOf(Parse parse) {
  try {
    parse();
  } catch (const BagError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

/// Asserts that parseCloud and the generated PointCloud2::deserialize agree on `bytes`: both
/// fail with the same message or both give the same members, the data seen in place.
void expectSameAsFullDeserialization(const std::vector<std::uint8_t>& bytes,
                                     const std::string& label) {
  SCOPED_TRACE(label);
  sensor_msgs::msg::PointCloud2 full;
  detail::CloudView view;
  const auto full_error =
      errorOf([&] { full = detail::deserializeCdr<sensor_msgs::msg::PointCloud2>(bytes, kWhat); });
  const auto view_error = errorOf([&] { view = detail::parseCloud(bytes, kWhat); });
  ASSERT_EQ(full_error, view_error);
  if (full_error) {
    EXPECT_NE(full_error->find(kWhat), std::string::npos) << *full_error;
    return;
  }
  EXPECT_EQ(view.header, full.header());
  EXPECT_EQ(view.height, full.height());
  EXPECT_EQ(view.width, full.width());
  EXPECT_EQ(view.fields, full.fields());
  EXPECT_EQ(view.is_bigendian, full.is_bigendian());
  EXPECT_EQ(view.point_step, full.point_step());
  EXPECT_EQ(view.row_step, full.row_step());
  EXPECT_EQ(view.is_dense, full.is_dense());
  ASSERT_EQ(view.data.size, full.data().size());
  EXPECT_TRUE(std::equal(full.data().begin(), full.data().end(), view.data.data));
  if (view.data.size > 0) {  // a view into the message, not a copy
    EXPECT_GE(view.data.data, bytes.data());
    EXPECT_LE(view.data.data + view.data.size, bytes.data() + bytes.size());
  }
}

TEST(PointCloudView, AgreesWithFastCdrOnEveryTruncation) {
  const std::vector<std::uint8_t> bytes = encodeLidarSweep(test::makeSweep(3'000'000'001LL, 6, 2));
  expectSameAsFullDeserialization(bytes, "whole");
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    const std::vector<std::uint8_t> cut(bytes.begin(),
                                        bytes.begin() + static_cast<std::ptrdiff_t>(length));
    expectSameAsFullDeserialization(cut, "first " + std::to_string(length) + " bytes");
    // Every strict prefix lacks at least is_dense, so every one is a clear error.
    const auto error = errorOf([&] { decodeLidarSweep(cut); });
    ASSERT_TRUE(error.has_value()) << length;
    EXPECT_NE(error->find(kWhat), std::string::npos) << *error;
    EXPECT_TRUE(errorOf([&] { decodePointLabels(cut); }).has_value()) << length;
  }
}

TEST(PointCloudView, AgreesWithFastCdrOnEveryCorruptedByte) {
  const std::vector<std::uint8_t> bytes = encodeLidarSweep(test::makeSweep(77, 4, 5));
  for (std::size_t at = 0; at < bytes.size(); ++at) {
    for (std::uint8_t value : {std::uint8_t{0x00}, std::uint8_t{0x7F}, std::uint8_t{0xFF}}) {
      std::vector<std::uint8_t> corrupt = bytes;
      corrupt[at] = value;
      expectSameAsFullDeserialization(corrupt,
                                      "byte " + std::to_string(at) + " = " + std::to_string(value));
      // The decoder either gives a sweep or a BagError, whatever the damage.
      const auto error = errorOf([&] {
        const DecodedSweep decoded = decodeLidarSweep(corrupt);
        EXPECT_LE(decoded.sweep.points.size() + decoded.dropped_points, 4U * 256U);
      });
      if (error) {
        EXPECT_NE(error->find(kWhat), std::string::npos) << *error;
      }
    }
  }
}

TEST(PointCloudView, ReadsBigEndianCdr) {
  std::vector<std::uint8_t> data(2 * 16, 0);
  for (std::size_t i = 0; i < 2; ++i) {
    put(data, i * 16 + 0, 1.5F + static_cast<float>(i));
    put(data, i * 16 + 4, -2.0F);
    put(data, i * 16 + 8, 0.25F);
    put(data, i * 16 + 12, static_cast<std::uint16_t>(7 + i));
  }
  const std::vector<test::PackedField> fields = {
      {"x", 0, kFloat32}, {"y", 4, kFloat32}, {"z", 8, kFloat32}, {"ring", 12, kUint16}};
  const auto little =
      test::packPointCloud2(12, 345, "lidar", 1, 2, fields, false, 16, 32, data, true);
  const auto big =
      test::packPointCloud2(12, 345, "lidar", 1, 2, fields, false, 16, 32, data, true, true);
  ASSERT_NE(little, big);
  EXPECT_EQ(big[1], 0x00);  // CDR_BE encapsulation
  expectSameAsFullDeserialization(big, "big-endian CDR");
  const DecodedSweep from_big = decodeLidarSweep(big);
  const DecodedSweep from_little = decodeLidarSweep(little);
  EXPECT_EQ(from_big.sweep.stamp, 12'000'000'345LL);
  ASSERT_EQ(from_big.sweep.points.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(from_big.sweep.points[i].x, from_little.sweep.points[i].x);
    EXPECT_EQ(from_big.sweep.points[i].ring, from_little.sweep.points[i].ring);
  }
  EXPECT_EQ(from_big.sweep.points[1].x, 2.5F);
  EXPECT_EQ(from_big.sweep.points[1].ring, 8);
  // Truncated big-endian messages fail like little-endian ones.
  for (std::size_t length = 0; length < big.size(); ++length) {
    const std::vector<std::uint8_t> cut(big.begin(),
                                        big.begin() + static_cast<std::ptrdiff_t>(length));
    EXPECT_TRUE(errorOf([&] { decodeLidarSweep(cut); }).has_value()) << length;
  }
}

/// A sweep with NaN and infinite points in our layout, and the same points with ring as
/// UINT32 (so they are converted field by field) and with 8 bytes of padding per point.
struct ThreeLayouts {
  std::vector<std::uint8_t> ours, converted, padded;
};

ThreeLayouts threeLayouts(const LidarSweep& sweep) {
  const std::size_t n = sweep.points.size();
  std::vector<std::uint8_t> converted(n * 24, 0);
  std::vector<std::uint8_t> padded(n * 32, 0xAB);
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& p = sweep.points[i];
    for (auto* data : {&converted, &padded}) {
      const std::size_t base = i * (data == &padded ? 32 : 24);
      put(*data, base + 0, p.x);
      put(*data, base + 4, p.y);
      put(*data, base + 8, p.z);
      put(*data, base + 12, p.intensity);
      if (data == &padded) {
        put(*data, base + 16, p.ring);
      } else {
        put(*data, base + 16, static_cast<std::uint32_t>(p.ring));
      }
      put(*data, base + 20, p.time);
    }
  }
  const auto pack = [&](std::uint8_t ring_type, std::uint32_t step,
                        const std::vector<std::uint8_t>& data) {
    return test::packPointCloud2(1, 2, "lidar", 1, static_cast<std::uint32_t>(n),
                                 {{"x", 0, kFloat32},
                                  {"y", 4, kFloat32},
                                  {"z", 8, kFloat32},
                                  {"intensity", 12, kFloat32},
                                  {"ring", 16, ring_type},
                                  {"time", 20, kFloat32}},
                                 false, step, static_cast<std::uint32_t>(n * step), data, false);
  };
  return {encodeLidarSweep(sweep), pack(kUint32, 24, converted), pack(kUint16, 32, padded)};
}

void expectSamePoints(const DecodedSweep& a, const DecodedSweep& b) {
  EXPECT_EQ(a.dropped_points, b.dropped_points);
  ASSERT_EQ(a.sweep.points.size(), b.sweep.points.size());
  for (std::size_t i = 0; i < a.sweep.points.size(); ++i) {
    const LidarPoint& p = a.sweep.points[i];
    const LidarPoint& q = b.sweep.points[i];
    EXPECT_EQ(p.x, q.x);
    EXPECT_EQ(p.y, q.y);
    EXPECT_EQ(p.z, q.z);
    EXPECT_EQ(std::isnan(p.intensity), std::isnan(q.intensity));
    if (!std::isnan(p.intensity)) {
      EXPECT_EQ(p.intensity, q.intensity);
    }
    EXPECT_EQ(p.ring, q.ring);
    EXPECT_EQ(p.time, q.time);
  }
}

TEST(PointCloudView, WholePointCopyMatchesFieldByFieldConversion) {
  LidarSweep sweep = test::makeSweep(5, 200, 11);
  constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  sweep.points[0].x = kNan;
  sweep.points[17].y = -kInf;
  sweep.points[18].z = kInf;
  sweep.points[199].time = kNan;
  sweep.points[50].intensity = kNan;  // kept: not geometry
  sweep.points[60].ring = 65535;
  const ThreeLayouts layouts = threeLayouts(sweep);
  const DecodedSweep ours = decodeLidarSweep(layouts.ours);
  const DecodedSweep converted = decodeLidarSweep(layouts.converted);
  const DecodedSweep padded = decodeLidarSweep(layouts.padded);
  EXPECT_EQ(ours.dropped_points, 4U);
  ASSERT_EQ(ours.sweep.points.size(), 196U);
  EXPECT_EQ(ours.sweep.points[0].x, sweep.points[1].x);
  EXPECT_EQ(ours.sweep.points[57].ring, 65535);  // point 60 after three dropped
  expectSamePoints(ours, converted);
  expectSamePoints(ours, padded);
}

TEST(PointCloudView, PointLabelsReadInPlaceAcrossRows) {
  // Two rows of three labels, rows padded to 16 bytes.
  std::vector<std::uint8_t> data(32, 0xCD);
  for (std::uint32_t r = 0; r < 2; ++r) {
    for (std::uint32_t c = 0; c < 3; ++c) put(data, r * 16 + c * 4, 100 * r + c);
  }
  const auto bytes = test::packPointCloud2(0, 9, "lidar", 2, 3, {{"object_id", 0, kUint32}}, false,
                                           4, 16, data, true);
  expectSameAsFullDeserialization(bytes, "labels");
  EXPECT_EQ(decodePointLabels(bytes).object_ids,
            (std::vector<std::uint32_t>{0, 1, 2, 100, 101, 102}));
}

}  // namespace
}  // namespace duloc::bag
