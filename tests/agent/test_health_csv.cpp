// The --health-out file: its header, the state names it spells, one row per pose of a real
// offline run (the synthetic yard), sigmas with 4 decimals, a clear error for a bad path.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "../core/synthetic_yard.hpp"
#include "duloc/localization/localization_run.hpp"
#include "health_csv.hpp"

namespace duloc::localization {
namespace {

namespace fs = std::filesystem;
using core::testing::SyntheticYard;

/// A scratch file in the temp directory, removed at the end of the test.
struct ScratchFile {
  fs::path path =
      fs::temp_directory_path() / ("duloc_health_" + std::to_string(::getpid()) + ".csv");
  ~ScratchFile() { fs::remove(path); }
};

TEST(HealthCsv, OneRowPerPoseWithTheFilesStateNames) {
  EXPECT_STREQ(agent_app::toCsvName(core::HealthState::kCvFallback), "CV");
  EXPECT_STREQ(agent_app::toCsvName(core::HealthState::kInitializing), "INITIALIZING");
  // The rows of a real run, and one of each other state.
  const core::PriorMap prior = SyntheticYard::priorMap();
  RunOptions options;
  options.health = core::HealthMonitorParams{};
  LocalizationRun run(options, &prior);
  SyntheticYard yard(2.0);
  run.run(yard);
  std::vector<PoseHealth> rows = run.summary().pose_health;
  ASSERT_FALSE(rows.empty());
  ASSERT_EQ(rows.size(), run.summary().poses.size());
  const StampNs last = rows.back().stamp;
  rows.push_back({last + 1, core::HealthState::kDegraded, 0.31234, 0.05});
  rows.push_back({last + 2, core::HealthState::kCvFallback, 0.4, 0.06});
  rows.push_back({last + 3, core::HealthState::kLost, 2.5, 1.0});
  rows.push_back({last + 4, core::HealthState::kInitializing, 1.0, 1.0});
  const ScratchFile file;
  agent_app::writeHealthCsv(file.path.string(), rows);

  std::ifstream in(file.path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "stamp_ns,state,sigma_h_m,sigma_v_m");
  const std::regex row_format(R"((\d+),([A-Z]+),(\d+\.\d{4}),(\d+\.\d{4}))");
  std::vector<std::string> lines;
  std::set<std::string> states;
  while (std::getline(in, line)) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(line, m, row_format)) << line;
    ASSERT_LT(lines.size(), rows.size());
    EXPECT_EQ(std::stoll(m[1].str()), rows[lines.size()].stamp);
    states.insert(m[2].str());
    lines.push_back(line);
  }
  EXPECT_EQ(lines.size(), rows.size());
  EXPECT_EQ(states, (std::set<std::string>{"TRACKING", "DEGRADED", "CV", "LOST", "INITIALIZING"}));
  EXPECT_EQ(lines[lines.size() - 4], std::to_string(last + 1) + ",DEGRADED,0.3123,0.0500");
}

TEST(HealthCsv, AFileThatCannotBeWrittenIsNamed) {
  try {
    agent_app::writeHealthCsv("/nonexistent_dir/health.csv", {});
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent_dir/health.csv"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace duloc::localization
