// duloc-agent as a user calls it: `replay` and `live` each list their own options and the shared
// ones, a misspelt subcommand or a replay without its bag is a clear error, and the flag-only
// call of earlier releases still runs (as the subcommand it implies) with one deprecation line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "duloc/common/dds_shm_cleanup.hpp"
#include "duloc/common/run_command.hpp"
#include "map_service_support.hpp"

namespace duloc::agent_app {
namespace {

namespace fs = std::filesystem;
namespace mst = map_service::testing;

const std::string kAgent = std::string(DULOC_AGENT_CLI_BIN_DIR) + "/duloc-agent";
const fs::path kFixture = DULOC_AGENT_CLI_FIXTURE;
const std::string kDeprecation = "duloc-agent: calling without 'replay' or 'live' is deprecated; ";

using Outcome = process::CommandResult;

class AgentCli : public ::testing::Test {
 protected:
  static Outcome run(const std::vector<std::string>& arguments) {
    std::vector<std::string> argv{kAgent};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    process::CommandOptions options;
    options.timeout_s = 60.0;
    return process::runCommand(argv, options);
  }

  mst::TempDir dir_{"agent_cli"};
};

/// Whether the help text lists `option` as one of its options (at the start of a line).
bool listsOption(const std::string& help, const std::string& option) {
  std::istringstream lines(help);
  for (std::string line; std::getline(lines, line);) {
    const auto first = line.find_first_not_of(' ');
    if (first != std::string::npos && line.compare(first, option.size() + 1, option + " ") == 0)
      return true;
  }
  return false;
}

const std::vector<std::string> kSharedOptions{"--mode", "--config", "--estimator-config",
                                              "--out",  "--stats",  "--log-level"};
const std::vector<std::string> kReplayOptions{"--bag",          "--tiles",      "--initial-pose",
                                              "--evidence-out", "--health-out", "--evidence-cell",
                                              "--point-budget"};
const std::vector<std::string> kLiveOptions{"--vehicle", "--source",       "--map-server",
                                            "--domain",  "--rate",         "--profiles",
                                            "--fault",   "--start-timeout"};

void expectLists(const std::string& help, const std::vector<std::string>& options, bool listed) {
  for (const std::string& option : options)
    EXPECT_EQ(listsOption(help, option), listed) << option << " in\n" << help;
}

TEST_F(AgentCli, TopLevelHelpListsBothSubcommands) {
  const Outcome help = run({"--help"});
  ASSERT_EQ(help.exit_code, 0) << help.err;
  EXPECT_TRUE(listsOption(help.out, "replay")) << help.out;
  EXPECT_TRUE(listsOption(help.out, "live")) << help.out;
  expectLists(help.out, kReplayOptions, false);
  expectLists(help.out, kLiveOptions, false);
}

/// A subcommand's help: exit 0, its own options and the shared ones, none of the other's.
void expectHelpLists(const Outcome& help, const std::vector<std::string>& own,
                     const std::vector<std::string>& other) {
  ASSERT_EQ(help.exit_code, 0) << help.err;
  expectLists(help.out, own, true);
  expectLists(help.out, kSharedOptions, true);
  expectLists(help.out, other, false);
}

TEST_F(AgentCli, ReplayHelpListsItsOwnOptionsAndTheSharedOnes) {
  expectHelpLists(run({"replay", "--help"}), kReplayOptions, kLiveOptions);
}

TEST_F(AgentCli, LiveHelpListsItsOwnOptionsAndTheSharedOnes) {
  expectHelpLists(run({"live", "--help"}), kLiveOptions, kReplayOptions);
}

TEST_F(AgentCli, AnUnknownSubcommandIsNamedWithTheTwoThereAre) {
  const Outcome call = run({"replya", "--bag", "d/IGV01"});
  EXPECT_NE(call.exit_code, 0);
  EXPECT_NE(call.err.find("duloc-agent: unknown subcommand 'replya': give 'replay'"),
            std::string::npos)
      << call.err;
  EXPECT_NE(call.err.find("or 'live'"), std::string::npos) << call.err;
}

TEST_F(AgentCli, NoSubcommandIsAnError) {
  const Outcome call = run({});
  EXPECT_NE(call.exit_code, 0);
  EXPECT_NE(call.err.find("duloc-agent: no subcommand: give 'replay'"), std::string::npos)
      << call.err;
}

TEST_F(AgentCli, ReplayWithoutABagSaysSo) {
  const Outcome call =
      run({"replay", "--tiles", dir_.path().string(), "--out", (dir_.path() / "e.tum").string()});
  EXPECT_NE(call.exit_code, 0);
  EXPECT_NE(call.err.find("--bag is required"), std::string::npos) << call.err;
  EXPECT_EQ(call.err.find(kDeprecation), std::string::npos) << call.err;
  EXPECT_FALSE(fs::exists(dir_.path() / "e.tum"));
}

TEST_F(AgentCli, LiveWithoutASourceSaysSo) {
  const Outcome call = run({"live", "--vehicle", "IGV01"});
  EXPECT_NE(call.exit_code, 0);
  EXPECT_NE(call.err.find("--source is required"), std::string::npos) << call.err;
}

TEST_F(AgentCli, EachSubcommandRefusesTheOthersOptions) {
  const Outcome replay =
      run({"replay", "--bag", "b", "--tiles", "t", "--out", "e.tum", "--source", "bag:b"});
  EXPECT_NE(replay.exit_code, 0);
  EXPECT_NE(replay.err.find("--source"), std::string::npos) << replay.err;
  const Outcome live = run({"live", "--source", "bag:b", "--health-out", "h.csv"});
  EXPECT_NE(live.exit_code, 0);
  EXPECT_NE(live.err.find("--health-out"), std::string::npos) << live.err;
}

/// The flag-only call, on the yard fixture of the DDS tests (made once, by its script).
class AgentCliFlagOnly : public AgentCli {
 protected:
  static void SetUpTestSuite() {
    const std::string command = std::string(DULOC_AGENT_CLI_FIXTURE_SCRIPT) + " " +
                                DULOC_AGENT_CLI_BIN_DIR + " " + kFixture.string();
    ASSERT_EQ(std::system(command.c_str()), 0) << "fixture: " << command;
  }

  void TearDown() override { process::removeDdsFiles({}, domain_); }

  int domain_ = mst::testDomain();
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST_F(AgentCliFlagOnly, StillRunsAsTheSubcommandItImpliesWithOneDeprecationLine) {
  const std::string bag = (kFixture / "d" / "IGV01").string();
  const std::string tiles = (kFixture / "tiles").string();
  const fs::path flags_tum = dir_.path() / "flags.tum";
  const fs::path replay_tum = dir_.path() / "replay.tum";
  const Outcome flags =
      run({"--bag", bag, "--tiles", tiles, "--out", flags_tum.string(), "--log-level", "warn"});
  ASSERT_EQ(flags.exit_code, 0) << flags.err;
  EXPECT_EQ(count(flags.err, kDeprecation), 1u) << flags.err;
  EXPECT_NE(flags.err.find("call 'duloc-agent replay ...' instead"), std::string::npos)
      << flags.err;
  const Outcome replay = run({"replay", "--bag", bag, "--tiles", tiles, "--out",
                              replay_tum.string(), "--log-level", "warn"});
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  EXPECT_EQ(replay.err.find(kDeprecation), std::string::npos) << replay.err;
  EXPECT_FALSE(readFile(flags_tum).empty());
  EXPECT_EQ(readFile(flags_tum), readFile(replay_tum)) << "the flag-only call is the replay";

  // --source: the live agent (on a local tile store, as fast as possible).
  const fs::path live_tum = dir_.path() / "live.tum";
  const Outcome live = run({"--vehicle", "IGV01", "--source", "bag:" + bag, "--map-server",
                            "dir:" + tiles, "--rate", "0", "--domain", std::to_string(domain_),
                            "--out", live_tum.string(), "--log-level", "warn"});
  ASSERT_EQ(live.exit_code, 0) << live.err;
  EXPECT_EQ(count(live.err, kDeprecation), 1u) << live.err;
  EXPECT_NE(live.err.find("call 'duloc-agent live ...' instead"), std::string::npos) << live.err;
  EXPECT_FALSE(readFile(live_tum).empty());
}

}  // namespace
}  // namespace duloc::agent_app
