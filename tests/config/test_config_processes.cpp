// duloc-agent and duloc-mapbuild as processes: a calibration file with a missing key, or none at
// all, ends them with a non-zero exit and a message naming the key (or what to pass).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "config_test_files.hpp"

namespace duloc::config {
namespace {

using testing::ScratchDir;

struct Outcome {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr
};

Outcome runProgram(const std::string& command) {
  Outcome outcome;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return outcome;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) outcome.output += buffer.data();
  const int status = ::pclose(pipe);
  outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return outcome;
}

/// The sample vehicle.yaml without its IMU's rate_hz line.
std::string calibrationWithoutRate() {
  std::string text = testing::readText(std::string(DULOC_SOURCE_DIR) + "/deploy/config/vehicle.yaml");
  const std::size_t at = text.find("  rate_hz:");
  EXPECT_NE(at, std::string::npos);
  text.erase(at, text.find('\n', at) - at + 1);
  return text;
}

TEST(ConfigProcesses, AgentRefusesACalibrationWithAMissingKey) {
  ScratchDir dir;
  const std::string config = dir.write("vehicle.yaml", calibrationWithoutRate());
  const Outcome run = runProgram(std::string(DULOC_AGENT_BIN) + " replay --bag " + dir.path().string() + " --tiles " +
                                 dir.path().string() + " --out " + dir.file("est.tum") + " --config " + config);
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find(config + ": imu.rate_hz: missing required key"), std::string::npos) << run.output;
}

TEST(ConfigProcesses, AgentReadsTheBagDirectorysCalibration) {
  ScratchDir dir;
  dir.write("vehicle.yaml", calibrationWithoutRate());
  const Outcome run = runProgram(std::string(DULOC_AGENT_BIN) + " replay --bag " + dir.path().string() + " --tiles " +
                                 dir.path().string() + " --out " + dir.file("est.tum"));
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("vehicle.yaml: imu.rate_hz: missing required key"), std::string::npos) << run.output;
}

TEST(ConfigProcesses, LiveAgentRefusesACalibrationWithAMissingKey) {
  ScratchDir dir;
  dir.write("vehicle.yaml", calibrationWithoutRate());
  const Outcome run = runProgram(std::string(DULOC_AGENT_BIN) + " live --vehicle IGV01 --source bag:" + dir.path().string() +
                                 " --map-server dir:" + dir.path().string());
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("vehicle.yaml: imu.rate_hz: missing required key"), std::string::npos) << run.output;
}

TEST(ConfigProcesses, AgentWithoutACalibrationSaysWhatToPass) {
  ScratchDir dir;
  const Outcome run = runProgram(std::string(DULOC_AGENT_BIN) + " replay --bag " + dir.path().string() + " --tiles " +
                                 dir.path().string() + " --out " + dir.file("est.tum"));
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("no vehicle calibration: pass --config vehicle.yaml"), std::string::npos) << run.output;
}

TEST(ConfigProcesses, AgentRefusesAnUnknownEstimatorKey) {
  ScratchDir dir;
  const std::string estimator = dir.write("estimator.yaml", "update:\n  max_iteratons: 3\n");
  const Outcome run = runProgram(std::string(DULOC_AGENT_BIN) + " replay --bag " + dir.path().string() + " --tiles " +
                                 dir.path().string() + " --out " + dir.file("est.tum") + " --config " +
                                 DULOC_SOURCE_DIR + "/deploy/config/vehicle.yaml --estimator-config " + estimator);
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find(estimator + ": update.max_iteratons: unknown key"), std::string::npos) << run.output;
}

TEST(ConfigProcesses, MapbuildRefusesACalibrationWithAMissingKey) {
  ScratchDir dir;
  const std::string config = dir.write("vehicle.yaml", calibrationWithoutRate());
  const Outcome run = runProgram(std::string(DULOC_MAPBUILD_BIN) + " --survey " + dir.path().string() + " --out " +
                                 dir.file("map.pcd") + " --config " + config);
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find(config + ": imu.rate_hz: missing required key"), std::string::npos) << run.output;
}

TEST(ConfigProcesses, MapbuildWithoutACalibrationSaysWhatToPass) {
  ScratchDir dir;
  const Outcome run =
      runProgram(std::string(DULOC_MAPBUILD_BIN) + " --survey " + dir.path().string() + " --out " + dir.file("map.pcd"));
  EXPECT_NE(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("no vehicle calibration: pass --config vehicle.yaml"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace duloc::config
