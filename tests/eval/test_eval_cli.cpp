// duloc-eval as a program: JSON output, exit status and messages on bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "duloc/common/run_command.hpp"
#include "duloc/common/tum.hpp"
#include "eval_fixtures.hpp"

namespace duloc::eval {
namespace {

namespace fs = std::filesystem;

using RunResult = process::CommandResult;

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class EvalCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ =
        fs::temp_directory_path() / ("duloc_eval_cli_" + std::to_string(::getpid()) + "_" + test);
    fs::create_directories(dir_);
    gt_ = fixtures::sample(fixtures::circleArc, fixtures::kStartNs,
                           fixtures::kStartNs + 10 * kNsPerSecond, fixtures::kGtPeriodNs);
    writeTum(path("gt.tum"), gt_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// Writes the ground truth moved by `offset` as the estimate.
  void writeOffsetEstimate(const Eigen::Vector3d& offset) const {
    writeTum(path("est.tum"), fixtures::transformed(gt_, [&](const StampedPose& pose) {
               StampedPose moved = pose;
               moved.position += offset;
               return moved;
             }));
  }

  static RunResult run(std::vector<std::string> arguments) {
    arguments.insert(arguments.begin(), DULOC_EVAL_BIN);
    return process::runCommand(arguments);
  }

  std::vector<std::string> standardArguments(const std::vector<std::string>& more = {}) const {
    std::vector<std::string> arguments{"--gt",          path("gt.tum"), "--est",
                                       path("est.tum"), "--json",       path("out.json")};
    arguments.insert(arguments.end(), more.begin(), more.end());
    return arguments;
  }

  nlohmann::json readJson() const { return nlohmann::json::parse(readText(path("out.json"))); }

  fs::path dir_;
  Trajectory gt_;
};

TEST_F(EvalCli, HelpListsOptions) {
  const RunResult result = run({"--help"});
  EXPECT_EQ(result.exit_code, 0);
  for (const char* option : {"--gt", "--est", "--json", "--align", "--max-dt"}) {
    EXPECT_NE(result.out.find(option), std::string::npos) << option;
  }
}

TEST_F(EvalCli, WritesEveryRequiredKey) {
  writeOffsetEstimate(Eigen::Vector3d(0.0, 0.0, 0.25));
  const RunResult result = run(standardArguments());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = readJson();
  for (const char* key :
       {"ate_mean_m", "ate_rmse_m", "ate_max_m", "ate_h_mean_m", "ate_h_max_m", "ate_v_mean_m",
        "ate_v_max_m", "lateral_mean_m", "lateral_max_m", "longitudinal_mean_m",
        "longitudinal_max_m", "yaw_mean_deg", "yaw_max_deg", "availability", "poses"}) {
    ASSERT_TRUE(json.contains(key)) << key;
    EXPECT_TRUE(json[key].is_number()) << key;
  }
  EXPECT_NEAR(json["ate_mean_m"].get<double>(), 0.25, 2e-6);
  EXPECT_NEAR(json["ate_max_m"].get<double>(), 0.25, 2e-6);
  EXPECT_NEAR(json["lateral_max_m"].get<double>(), 0.0, 2e-6);  // vertical offset only
  EXPECT_NEAR(json["ate_h_max_m"].get<double>(), 0.0, 2e-6);
  EXPECT_NEAR(json["ate_v_mean_m"].get<double>(), 0.25, 2e-6);
  EXPECT_NEAR(json["ate_v_max_m"].get<double>(), 0.25, 2e-6);
  EXPECT_NEAR(json["availability"].get<double>(), 0.0, 1e-12);  // 0.25 m > 0.2 m everywhere
  EXPECT_EQ(json["poses"].get<std::size_t>(), gt_.size());
  EXPECT_NE(result.out.find("ATE"), std::string::npos) << result.out;
}

TEST_F(EvalCli, AlignRemovesMapOffset) {
  writeOffsetEstimate(Eigen::Vector3d(2.0, -1.0, 0.0));
  ASSERT_EQ(run(standardArguments()).exit_code, 0);
  EXPECT_NEAR(readJson()["ate_mean_m"].get<double>(), std::sqrt(5.0), 2e-6);
  const RunResult result = run(standardArguments({"--align"}));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = readJson();
  EXPECT_LT(json["ate_max_m"].get<double>(), 2e-6);
  EXPECT_TRUE(json["aligned"].get<bool>());
  EXPECT_NEAR(json["availability"].get<double>(), 1.0, 1e-12);
}

TEST_F(EvalCli, MissingFileIsNamed) {
  const RunResult result =
      run({"--gt", path("gt.tum"), "--est", path("none.tum"), "--json", path("out.json")});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find(path("none.tum")), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(path("out.json")));
}

TEST_F(EvalCli, MalformedLineIsNamed) {
  {
    std::ofstream out(path("est.tum"));
    out << "# estimate\n1700000000.0 0 0 0 0 0 0 1\n1700000000.1 1 2 x 0 0 0 1\n";
  }
  const RunResult result = run(standardArguments());
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find(path("est.tum") + ":3"), std::string::npos) << result.err;
}

TEST_F(EvalCli, NoOverlapIsAnError) {
  writeTum(path("est.tum"),
           fixtures::sample(fixtures::circleArc, fixtures::kStartNs + 60 * kNsPerSecond,
                            fixtures::kStartNs + 70 * kNsPerSecond, fixtures::kEst100HzNs));
  const RunResult result = run(standardArguments());
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("overlap"), std::string::npos) << result.err;
}

TEST_F(EvalCli, MissingRequiredOptionIsAnError) {
  const RunResult result = run({"--gt", path("gt.tum"), "--json", path("out.json")});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("--est"), std::string::npos) << result.err;
}

TEST_F(EvalCli, NegativeMaxDtIsNamed) {
  writeOffsetEstimate(Eigen::Vector3d::Zero());
  const RunResult result = run(standardArguments({"--max-dt", "-1"}));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("max_dt_s"), std::string::npos) << result.err;
}

TEST_F(EvalCli, UnwritableJsonIsNamed) {
  writeOffsetEstimate(Eigen::Vector3d::Zero());
  const std::string bad = path("no_such_dir") + "/out.json";
  const RunResult result = run({"--gt", path("gt.tum"), "--est", path("est.tum"), "--json", bad});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find(bad), std::string::npos) << result.err;
}

}  // namespace
}  // namespace duloc::eval
