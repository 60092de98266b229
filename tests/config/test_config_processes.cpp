// duloc-agent and duloc-mapbuild as processes: a calibration file with a missing key, or none at
// all, ends them with a non-zero exit and a message naming the key (or what to pass).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config_test_files.hpp"
#include "duloc/common/run_command.hpp"

namespace duloc::config {
namespace {

using testing::ScratchDir;

/// `argv` run to its end; its stdout and stderr in `out`.
process::CommandResult runProgram(const std::vector<std::string>& argv) {
  process::CommandOptions options;
  options.merge_stderr = true;
  return process::runCommand(argv, options);
}

/// The sample vehicle.yaml without its IMU's rate_hz line.
std::string calibrationWithoutRate() {
  std::string text =
      testing::readText(std::string(DULOC_SOURCE_DIR) + "/deploy/config/vehicle.yaml");
  const std::size_t at = text.find("  rate_hz:");
  EXPECT_NE(at, std::string::npos);
  text.erase(at, text.find('\n', at) - at + 1);
  return text;
}

TEST(ConfigProcesses, AgentRefusesACalibrationWithAMissingKey) {
  ScratchDir dir;
  const std::string config = dir.write("vehicle.yaml", calibrationWithoutRate());
  const auto run =
      runProgram({DULOC_AGENT_BIN, "replay", "--bag", dir.path().string(), "--tiles",
                  dir.path().string(), "--out", dir.file("est.tum"), "--config", config});
  EXPECT_NE(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find(config + ": imu.rate_hz: missing required key"), std::string::npos)
      << run.out;
}

TEST(ConfigProcesses, AgentReadsTheBagDirectorysCalibration) {
  ScratchDir dir;
  dir.write("vehicle.yaml", calibrationWithoutRate());
  const auto run = runProgram({DULOC_AGENT_BIN, "replay", "--bag", dir.path().string(), "--tiles",
                               dir.path().string(), "--out", dir.file("est.tum")});
  EXPECT_NE(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("vehicle.yaml: imu.rate_hz: missing required key"), std::string::npos)
      << run.out;
}

TEST(ConfigProcesses, LiveAgentRefusesACalibrationWithAMissingKey) {
  ScratchDir dir;
  dir.write("vehicle.yaml", calibrationWithoutRate());
  const auto run =
      runProgram({DULOC_AGENT_BIN, "live", "--vehicle", "IGV01", "--source",
                  "bag:" + dir.path().string(), "--map-server", "dir:" + dir.path().string()});
  EXPECT_NE(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("vehicle.yaml: imu.rate_hz: missing required key"), std::string::npos)
      << run.out;
}

TEST(ConfigProcesses, AgentWithoutACalibrationSaysWhatToPass) {
  ScratchDir dir;
  const auto run = runProgram({DULOC_AGENT_BIN, "replay", "--bag", dir.path().string(), "--tiles",
                               dir.path().string(), "--out", dir.file("est.tum")});
  EXPECT_NE(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("no vehicle calibration: pass --config vehicle.yaml"), std::string::npos)
      << run.out;
}

TEST(ConfigProcesses, AgentRefusesAnUnknownEstimatorKey) {
  ScratchDir dir;
  const std::string estimator = dir.write("estimator.yaml", "update:\n  max_iteratons: 3\n");
  const auto run = runProgram({DULOC_AGENT_BIN, "replay", "--bag", dir.path().string(), "--tiles",
                               dir.path().string(), "--out", dir.file("est.tum"), "--config",
                               std::string(DULOC_SOURCE_DIR) + "/deploy/config/vehicle.yaml",
                               "--estimator-config", estimator});
  EXPECT_NE(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find(estimator + ": update.max_iteratons: unknown key"), std::string::npos)
      << run.out;
}

TEST(ConfigProcesses, MapbuildRefusesACalibrationWithAMissingKey) {
  ScratchDir dir;
  const std::string config = dir.write("vehicle.yaml", calibrationWithoutRate());
  const auto run = runProgram({DULOC_MAPBUILD_BIN, "--survey", dir.path().string(), "--out",
                               dir.file("map.pcd"), "--config", config});
  EXPECT_NE(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find(config + ": imu.rate_hz: missing required key"), std::string::npos)
      << run.out;
}

TEST(ConfigProcesses, MapbuildWithoutACalibrationSaysWhatToPass) {
  ScratchDir dir;
  const auto run = runProgram(
      {DULOC_MAPBUILD_BIN, "--survey", dir.path().string(), "--out", dir.file("map.pcd")});
  EXPECT_NE(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("no vehicle calibration: pass --config vehicle.yaml"), std::string::npos)
      << run.out;
}

}  // namespace
}  // namespace duloc::config
