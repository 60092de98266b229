// A bag of per-head sweeps through BagSensorSource and FusingSensorSource: the mounts from the
// bag's /tf_static or from a given calibration; a head frame with neither is refused by name.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "duloc/bag/bag_sensor_source.hpp"
#include "duloc/bag/bag_writer.hpp"
#include "duloc/bag/message_definitions.hpp"
#include "duloc/bag/ros_codecs.hpp"
#include "duloc/bag/vehicle_topics.hpp"
#include "duloc/localization/fusing_sensor_source.hpp"

namespace duloc::localization {
namespace {

namespace fs = std::filesystem;
constexpr StampNs kT0 = 1'000'000'000LL;

LidarSweep headSweep(const std::string& frame, StampNs stamp) {
  LidarSweep sweep;
  sweep.frame_id = frame;
  sweep.stamp = stamp;
  LidarPoint p;
  p.x = 1.0F;
  p.ring = 2;
  sweep.points = {p};
  return sweep;
}

/// Two revolutions of both heads; /tf_static with the front head only when `rear_in_tf` is false.
fs::path writeBag(const std::string& name, bool rear_in_tf) {
  const fs::path dir =
      fs::temp_directory_path() / ("duloc_fusing_bag_" + name + std::to_string(::getpid()));
  fs::remove_all(dir);
  bag::BagWriter writer(dir.string(), {});
  const int tf =
      writer.addTopic(bag::standardTopicInfo(bag::kTfStaticTopic, bag::kTfMessageType, true));
  const int front =
      writer.addTopic(bag::standardTopicInfo(bag::kFrontLeftLidarTopic, bag::kPointCloud2Type));
  const int rear =
      writer.addTopic(bag::standardTopicInfo(bag::kRearRightLidarTopic, bag::kPointCloud2Type));
  std::vector<bag::StampedTransform> transforms = {
      {kT0, "base", "lidar_front_left", Eigen::Isometry3d(Eigen::Translation3d(7.0, 1.0, 1.0))}};
  if (rear_in_tf)
    transforms.push_back(
        {kT0, "base", "lidar_rear_right", Eigen::Isometry3d(Eigen::Translation3d(-7.0, 0.0, 1.0))});
  writer.write(tf, kT0, bag::encodeTfMessage(transforms));
  for (int k = 0; k < 2; ++k) {
    const StampNs t = kT0 + k * 100'000'000LL;
    writer.write(front, t + 100'000'000LL, bag::encodeLidarSweep(headSweep("lidar_front_left", t)));
    writer.write(rear, t + 100'000'000LL, bag::encodeLidarSweep(headSweep("lidar_rear_right", t)));
  }
  writer.close();
  return dir;
}

std::vector<LidarSweep> sweepsOf(SensorSource& source) {
  std::vector<LidarSweep> sweeps;
  while (auto frame = source.next()) {
    if (auto* sweep = std::get_if<LidarSweep>(&*frame)) sweeps.push_back(*sweep);
  }
  return sweeps;
}

TEST(FusingBagSource, MountsComeFromTfStatic) {
  const fs::path dir = writeBag("tf", true);
  bag::BagSensorSource bag_source(dir.string());
  ASSERT_EQ(bag_source.calibration().heads.size(), 2U);
  EXPECT_EQ(bag_source.calibration().heads[1].topic, bag::kRearRightLidarTopic);
  FusingSensorSource source(bag_source, bag_source.calibration());
  const std::vector<LidarSweep> sweeps = sweepsOf(source);
  ASSERT_EQ(sweeps.size(), 2U);
  EXPECT_EQ(sweeps[0].frame_id, "lidar");
  ASSERT_EQ(sweeps[0].points.size(), 2U);
  EXPECT_FLOAT_EQ(sweeps[0].points[0].x, 8.0F);
  EXPECT_FLOAT_EQ(sweeps[0].points[1].x, -6.0F);
  EXPECT_EQ(sweeps[0].points[1].ring, 18);
  fs::remove_all(dir);
}

TEST(FusingBagSource, AHeadWithNoMountIsRefusedByName) {
  const fs::path dir = writeBag("missing", false);
  bag::BagSensorSource bag_source(dir.string());
  FusingSensorSource source(bag_source, bag_source.calibration());
  try {
    sweepsOf(source);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'lidar_rear_right'"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(FusingBagSource, AGivenCalibrationWins) {
  const fs::path dir = writeBag("given", false);
  bag::BagSensorSourceOptions options;
  VehicleCalibration calibration;
  for (const char* frame : {"lidar_front_left", "lidar_rear_right"}) {
    LidarHeadCalibration head;
    head.frame_id = frame;
    head.topic = std::string(frame) == "lidar_front_left" ? bag::kFrontLeftLidarTopic
                                                          : bag::kRearRightLidarTopic;
    calibration.heads.push_back(head);
  }
  options.calibration = calibration;
  bag::BagSensorSource bag_source(dir.string(), options);
  FusingSensorSource source(bag_source, bag_source.calibration());
  const std::vector<LidarSweep> sweeps = sweepsOf(source);
  ASSERT_EQ(sweeps.size(), 2U);
  EXPECT_FLOAT_EQ(sweeps[0].points[0].x, 1.0F);  // identity mounts
  fs::remove_all(dir);
}

}  // namespace
}  // namespace duloc::localization
