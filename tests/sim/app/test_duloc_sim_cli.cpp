// duloc-sim as a user runs it: output layout, bag contents, world.json, determinism, clear errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "duloc/bag/bag_reader.hpp"
#include "duloc/common/run_command.hpp"
#include "duloc/common/tum.hpp"

namespace {

namespace fs = std::filesystem;

class DulocSimCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("duloc_sim_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// duloc-sim's exit code; its stdout and stderr in `output`.
  static int run(std::vector<std::string> arguments, std::string* output = nullptr) {
    arguments.insert(arguments.begin(), DULOC_SIM_BIN);
    duloc::process::CommandOptions options;
    options.merge_stderr = true;
    const duloc::process::CommandResult result = duloc::process::runCommand(arguments, options);
    if (output) *output = result.out;
    return result.exit_code;
  }

  fs::path dir_;
};

std::map<std::string, std::uint64_t> countTopics(const fs::path& bag) {
  duloc::bag::BagReader reader(bag.string());
  std::map<std::string, std::uint64_t> counts;
  while (auto message = reader.next()) ++counts[message->topic];
  return counts;
}

TEST_F(DulocSimCli, DriveWritesOneBagPerVehicleAndTheWorld) {
  std::string output;
  ASSERT_EQ(run({"drive", "--world", "yard", "--seed", "2", "--vehicles", "2", "--duration", "3",
                 "--changed", "0.25", "--dynamic", "2", "--imu-dropout", "1:0.5", "--out",
                 dir_.string(), "--stats", (dir_ / "stats.json").string()},
                &output),
            0)
      << output;
  for (const char* vehicle : {"IGV01", "IGV02"}) {
    const fs::path bag = dir_ / vehicle;
    ASSERT_TRUE(fs::exists(bag / "metadata.yaml")) << vehicle;
    const auto counts = countTopics(bag);
    EXPECT_EQ(counts.count("/lidar/points"), 0u) << "the fused topic left the default bags";
    EXPECT_EQ(counts.at("/lidar/front_left/points"), 30u);
    EXPECT_EQ(counts.at("/lidar/rear_right/points"), 30u);
    EXPECT_EQ(counts.at("/ground_truth/front_left/point_labels"), 30u);
    EXPECT_EQ(counts.at("/ground_truth/rear_right/point_labels"), 30u);
    EXPECT_EQ(counts.at("/tf_static"), 1u);
    EXPECT_NEAR(static_cast<double>(counts.at("/imu/data")), 250.0, 1.0);  // 300 less 0.5 s lost
    EXPECT_EQ(counts.at("/ground_truth/odom"), 150u);
    EXPECT_EQ(counts.at("/initialpose"), 1u);
    EXPECT_EQ(duloc::readTum((bag / "ground_truth.tum").string()).size(), 150u);
  }
  std::ifstream world_file(dir_ / "world.json");
  const nlohmann::json world = nlohmann::json::parse(world_file);
  EXPECT_EQ(world.at("fleet").size(), 2u);
  EXPECT_EQ(world.at("traffic").size(), 2u);
  const std::size_t slots = world.at("slots").size();
  const auto expected = static_cast<std::size_t>(std::lround(0.25 * static_cast<double>(slots)));
  EXPECT_EQ(world.at("changes").at("slots").size(), expected);
  EXPECT_EQ(world.at("changes").at("changed_slot_count").get<std::size_t>(), expected);
  std::ifstream stats_file(dir_ / "stats.json");
  const nlohmann::json stats = nlohmann::json::parse(stats_file);
  EXPECT_EQ(stats.at("sweeps").get<int>(), 60);
  EXPECT_GT(stats.at("rays_per_s").get<double>(), 1e6);
}

TEST_F(DulocSimCli, SameSeedSameGroundTruthAndWorld) {
  ASSERT_EQ(run({"drive", "--world", "yard", "--seed", "9", "--duration", "2", "--no-compress",
                 "--out", (dir_ / "a").string()}),
            0);
  ASSERT_EQ(run({"drive", "--world", "yard", "--seed", "9", "--duration", "2", "--no-compress",
                 "--out", (dir_ / "b").string()}),
            0);
  auto read = [](const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  };
  EXPECT_EQ(read(dir_ / "a/IGV01/ground_truth.tum"), read(dir_ / "b/IGV01/ground_truth.tum"));
  EXPECT_EQ(read(dir_ / "a/world.json"), read(dir_ / "b/world.json"));
  duloc::bag::BagReader a((dir_ / "a/IGV01").string());
  duloc::bag::BagReader b((dir_ / "b/IGV01").string());
  while (auto message_a = a.next()) {
    auto message_b = b.next();
    ASSERT_TRUE(message_b.has_value());
    ASSERT_EQ(message_a->data, message_b->data) << message_a->topic;
  }
}

TEST_F(DulocSimCli, SurveyKeepsFewerSweeps) {
  ASSERT_EQ(run({"survey", "--world", "yard", "--seed", "2", "--duration", "4", "--sweep-rate", "2",
                 "--out", dir_.string()}),
            0);
  const auto counts = countTopics(dir_ / "survey");
  EXPECT_EQ(counts.at("/lidar/front_left/points"), 8u);
  EXPECT_EQ(counts.at("/lidar/rear_right/points"), 8u);
  EXPECT_NEAR(static_cast<double>(counts.at("/imu/data")), 400.0, 1.0);
  EXPECT_GT(counts.at("/ins/odom"), 150u) << "the survey's RTK-INS at 50 Hz";
}

TEST_F(DulocSimCli, BadInputGetsAClearError) {
  std::string output;
  EXPECT_NE(run({"drive", "--world", "yard", "--changed", "1.5", "--out", dir_.string()}, &output),
            0);
  EXPECT_NE(output.find("changed"), std::string::npos) << output;
  EXPECT_NE(run({"drive", "--world", "moon", "--out", dir_.string()}, &output), 0);
  EXPECT_NE(
      run({"drive", "--world", "yard", "--imu-dropout", "5", "--out", dir_.string()}, &output), 0);
  EXPECT_NE(output.find("START:DURATION"), std::string::npos) << output;
  ASSERT_EQ(run({"drive", "--world", "yard", "--duration", "0.5", "--out", dir_.string()}), 0);
  EXPECT_NE(run({"drive", "--world", "yard", "--duration", "0.5", "--out", dir_.string()}, &output),
            0);
  EXPECT_NE(output.find("exists"), std::string::npos) << output;
  EXPECT_EQ(run({"--help"}, &output), 0);
  EXPECT_NE(output.find("survey"), std::string::npos);
}

}  // namespace
