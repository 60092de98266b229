// TUM files: round trip with exact stamps, clear errors on malformed lines.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "duloc/common/tum.hpp"

namespace duloc {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "_" + std::to_string(::getpid()) + ".tum"))
      .string();
}

TEST(Tum, RoundTripKeepsNanoseconds) {
  StampedPose pose;
  pose.stamp = 1'700'000'000'123'456'789LL;
  pose.position = Eigen::Vector3d(1.5, -2.25, 0.125);
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const std::string path = tempPath("roundtrip");
  writeTum(path, Trajectory({pose}));
  const Trajectory read = readTum(path);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read.poses()[0].stamp, pose.stamp);
  EXPECT_NEAR((read.poses()[0].position - pose.position).norm(), 0.0, 1e-6);
  EXPECT_NEAR(read.poses()[0].orientation.angularDistance(pose.orientation), 0.0, 1e-8);
  std::remove(path.c_str());
}

TEST(Tum, MalformedLineNamesFileAndLine) {
  const std::string path = tempPath("bad");
  {
    std::ofstream out(path);
    out << "# comment\n1.0 0 0 0 0 0 0 1\n2.0 0 0 zero 0 0 0 1\n";
  }
  try {
    readTum(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path + ":3"), std::string::npos) << error.what();
  }
  std::remove(path.c_str());
}

TEST(Tum, MissingFileIsAnError) {
  EXPECT_THROW(readTum("/nonexistent/dir/none.tum"), std::runtime_error);
}

}  // namespace
}  // namespace duloc
