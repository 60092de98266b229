// The survey side of duloc-mapbuild: clear errors for a missing survey, a bag without the
// survey's INS (/ins/odom, even when it has ground truth) or without sweeps; the INS poses and
// reported sigmas; labels attached only when they match the sweep; world.json reading and removal
// scoring.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "duloc/bag/bag_writer.hpp"
#include "duloc/bag/message_definitions.hpp"
#include "duloc/bag/ros_codecs.hpp"
#include "duloc/bag/vehicle_topics.hpp"
#include "duloc/common/tum.hpp"
#include "duloc/mapbuild/removal_score.hpp"
#include "duloc/mapbuild/survey_reader.hpp"
#include "duloc/mapbuild/world_labels.hpp"

namespace duloc::mapbuild {
namespace {
namespace fs = std::filesystem;

class SurveyReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("duloc_mapbuild_survey_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static LidarSweep sweepAt(StampNs stamp, std::size_t points) {
    LidarSweep sweep;
    sweep.stamp = stamp;
    for (std::size_t i = 0; i < points; ++i) {
      LidarPoint point;
      point.x = 5.0F + static_cast<float>(i);
      sweep.points.push_back(point);
      sweep.object_ids.push_back(static_cast<std::uint32_t>(i + 1));
    }
    return sweep;
  }

  /// A bag with the chosen topics: two sweeps (labels of the second one wrong in size), /ins/odom
  /// (`odom`); `truth` adds /ground_truth/odom and ground_truth.tum, which must never be read.
  void writeBag(bool lidar, bool odom, bool labels, bool truth = true) {
    bag::BagWriter writer((dir_ / "survey").string());
    const int lidar_topic =
        writer.addTopic(bag::standardTopicInfo(bag::kLidarTopic, bag::kPointCloud2Type));
    const int label_topic =
        writer.addTopic(bag::standardTopicInfo(bag::kPointLabelsTopic, bag::kPointCloud2Type));
    const int odom_topic =
        writer.addTopic(bag::standardTopicInfo(bag::kInsOdomTopic, bag::kOdometryType));
    const int truth_topic =
        writer.addTopic(bag::standardTopicInfo(bag::kGroundTruthOdomTopic, bag::kOdometryType));
    for (int k = 0; k < 2; ++k) {
      const StampNs stamp = kNsPerSecond * (10 + k);
      const LidarSweep sweep = sweepAt(stamp, 4);
      if (lidar) writer.write(lidar_topic, stamp + 100'000'000, bag::encodeLidarSweep(sweep));
      if (labels)
        writer.write(label_topic, stamp + 100'000'000,
                     bag::encodePointLabels(k == 0 ? sweep : sweepAt(stamp, 3)));
    }
    std::vector<StampedPose> truth_poses;
    for (int k = 0; k < 200; ++k) {
      InsOdom ins;
      ins.odom.pose.stamp = 10 * kNsPerSecond + k * 20'000'000LL;
      ins.odom.pose.position.x() = 0.01 * k;
      ins.pose_covariance.diagonal() << 9e-4, 9e-4, 9e-4, 4e-6, 4e-6, 4e-6;
      if (odom) writer.write(odom_topic, ins.odom.pose.stamp, bag::encodeInsOdom(ins));
      GroundTruthOdom true_pose = ins.odom;
      true_pose.pose.position.y() = 100.0;  // far from the INS: a reader of truth would show it
      truth_poses.push_back(true_pose.pose);
      if (truth)
        writer.write(truth_topic, true_pose.pose.stamp, bag::encodeGroundTruthOdom(true_pose));
    }
    writer.close();
    if (truth)
      writeTum((dir_ / "survey" / "ground_truth.tum").string(), Trajectory(std::move(truth_poses)));
  }

  fs::path dir_;
};

std::string errorOf(const std::string& path) {
  try {
    SurveyReader reader(path);
  } catch (const SurveyError& error) {
    return error.what();
  }
  return "";
}

TEST_F(SurveyReaderTest, NamesAMissingSurveyDirectory) {
  const std::string message = errorOf((dir_ / "nowhere").string());
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  EXPECT_NE(message.find("nowhere"), std::string::npos) << message;
}

TEST_F(SurveyReaderTest, RefusesABagWithoutTheInsEvenWithGroundTruth) {
  writeBag(true, false, true);
  const std::string message = errorOf((dir_ / "survey").string());
  EXPECT_NE(message.find("has no /ins/odom"), std::string::npos) << message;
  EXPECT_NE(message.find((dir_ / "survey").string()), std::string::npos) << message;
}

TEST_F(SurveyReaderTest, NamesABagWithoutSweepsAndADirectoryThatIsNoBag) {
  writeBag(false, true, false);
  EXPECT_NE(errorOf((dir_ / "survey").string()).find("/lidar/points"), std::string::npos);
  fs::create_directories(dir_ / "empty");
  EXPECT_NE(errorOf((dir_ / "empty").string()).find("cannot read the survey bag"),
            std::string::npos);
}

TEST_F(SurveyReaderTest, ReadsTheInsNotTheTruthAndAttachesMatchingLabelsOnly) {
  writeBag(true, true, true);
  SurveyReader reader((dir_ / "survey").string());
  ASSERT_EQ(reader.insTrajectory().size(), 200u);
  EXPECT_EQ(reader.insTrajectory().poses().back().position.y(), 0.0)
      << "read the truth instead of the INS";
  EXPECT_NE(reader.insSource().find("/ins/odom"), std::string::npos);
  EXPECT_NEAR(reader.insPositionSigma(), 0.03, 1e-9);
  EXPECT_NEAR(reader.insAngleSigma(), 0.002, 1e-9);
  EXPECT_EQ(reader.sweepCount(), 2u);
  EXPECT_TRUE(reader.hasLabels());
  for (int pass = 0; pass < 2; ++pass) {  // the builder reads the survey several times
    std::vector<std::size_t> labels;
    reader.forEachSweep(
        [&](const LidarSweep& sweep) { labels.push_back(sweep.object_ids.size()); });
    EXPECT_EQ(labels, (std::vector<std::size_t>{4, 0}));
    EXPECT_EQ(reader.stats().labelled_sweeps, 1u);
    EXPECT_EQ(reader.stats().mismatched_labels, 1u);
  }
}

TEST_F(SurveyReaderTest, AFusedSurveyCannotBeRecalibratedByHead) {
  writeBag(true, true, false);
  SurveyReader reader((dir_ / "survey").string());
  EXPECT_FALSE(reader.fusesHeads());
  VehicleCalibration calibration;
  calibration.heads.resize(1);
  calibration.heads[0].topic = "/lidar/front_left/points";
  EXPECT_THROW(reader.setCalibration(calibration), std::invalid_argument);
}

TEST(WorldLabels, MovingIdsAreTheFleetTrafficAndWorkingCranes) {
  const fs::path path =
      fs::temp_directory_path() / ("duloc_mapbuild_world_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(path);
    out << R"({"objects": [{"id": 1, "kind": "ground", "static": true},
                           {"id": 7, "kind": "container_stack", "static": false}],
               "fleet": [{"vehicle": "survey", "object_id": 30}],
               "traffic": [{"name": "truck01", "object_id": 31, "kind": "truck"}],
               "working_cranes_and_loads": [{"object_id": 32, "kind": "gantry_crane"}]})";
  }
  const WorldLabels labels = WorldLabels::read(path.string());
  EXPECT_FALSE(labels.isMoving(1));
  EXPECT_FALSE(labels.isMoving(7)) << "a parked container is static on the survey day";
  EXPECT_TRUE(labels.isMoving(30));
  EXPECT_TRUE(labels.isMoving(31));
  EXPECT_TRUE(labels.isMoving(32));
  EXPECT_EQ(labels.kindOf(31), "truck");
  EXPECT_EQ(labels.kindOf(0), "none");
  EXPECT_EQ(labels.kindOf(99), "unknown");
  {
    std::ofstream out(path);
    out << R"({"objects": [{"kind": "ground"}]})";
  }
  try {
    WorldLabels::read(path.string());
    ADD_FAILURE() << "an object without id was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos);
  }
  fs::remove(path);
  EXPECT_THROW(WorldLabels::read(path.string()), std::runtime_error);
}

TEST(RemovalScore, CountsOverTheDeskewedPointsThroughTheirSourceIndex) {
  WorldLabels labels;
  labels.addObject(1, "ground", false);
  labels.addObject(2, "container_stack", false);
  labels.addObject(9, "igv", true);
  RemovalScore score(labels);
  // Input sweep of 6 points; point 4 was dropped by the deskew.
  const std::vector<std::uint32_t> ids = {1, 9, 9, 2, 9, 9};
  score.add(ids, {0, 1, 2, 3, 5}, {0, 1, 0, 1, 1});
  EXPECT_EQ(score.truePositives(), 2u);
  EXPECT_EQ(score.falsePositives(), 1u);
  EXPECT_EQ(score.falseNegatives(), 1u);
  EXPECT_DOUBLE_EQ(score.precision(), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(score.recall(), 2.0 / 3.0);
  EXPECT_EQ(score.byKind().at("moving igv").removed, 2u);
  EXPECT_EQ(score.byKind().at("static container_stack").removed, 1u);
  score.add({}, {0}, {1});  // a sweep without labels is not scored
  EXPECT_EQ(score.scoredPoints(), 5u);
  EXPECT_THROW(score.add(ids, {7}, {0}), std::out_of_range);
}

}  // namespace
}  // namespace duloc::mapbuild
