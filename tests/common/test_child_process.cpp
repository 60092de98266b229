// ChildProcess and runCommand with real children (/bin/sh): exit codes and signals, output
// captured apart or merged, the environment, a stop with SIGTERM, a forked body, and a program
// that cannot be started.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <string>
#include <vector>

#include "duloc/common/child_process.hpp"
#include "duloc/common/run_command.hpp"
#include "scratch_dir.hpp"

namespace duloc::process {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> shell(const std::string& script) { return {"/bin/sh", "-c", script}; }

class ChildProcessTest : public ::testing::Test {
 protected:
  ChildOptions apart() const {
    ChildOptions options;
    options.stdout_path = (dir_ / "child.out").string();
    options.stderr_path = (dir_ / "child.err").string();
    options.append = false;
    options.die_with_parent = true;
    return options;
  }

  testing::ScratchDir scratch_{"duloc_child_process"};
  const fs::path& dir_ = scratch_.path();
};

TEST_F(ChildProcessTest, ReportsTheExitCodeAndCapturesStdoutAndStderrApart) {
  ChildProcess child("sh", shell("echo to-out; echo to-err >&2; exit 3"), apart());
  EXPECT_EQ(child.waitForExit(10.0), 3);
  EXPECT_FALSE(child.running());
  EXPECT_EQ(child.output(), "to-out\n");
  EXPECT_EQ(child.errors(), "to-err\n");
}

TEST_F(ChildProcessTest, StopsAChildWithSigterm) {
  ChildProcess child("sleeper", shell("exec sleep 30"), apart());
  EXPECT_TRUE(child.running());
  EXPECT_EQ(child.waitForExit(0.1), -1);  // still running
  const ChildUsage usage = child.stop(5.0);
  EXPECT_EQ(usage.signal, SIGTERM);
  EXPECT_EQ(usage.exit_code, 128 + SIGTERM);
  EXPECT_FALSE(child.running());
  EXPECT_EQ(child.stop().signal, SIGTERM);  // idempotent
}

TEST_F(ChildProcessTest, DeliversASignalAndReportsIt) {
  ChildProcess child("sleeper", shell("exec sleep 30"), apart());
  child.signal(SIGKILL);
  EXPECT_EQ(child.waitForExit(10.0), 128 + SIGKILL);
  child.signal(SIGTERM);  // ended: nothing to send
}

TEST_F(ChildProcessTest, AppendsBothStreamsToOneLogAndSetsTheEnvironment) {
  const std::string log = (dir_ / "run.log").string();
  {
    ChildProcess first("first", shell("echo one"), log);
    EXPECT_EQ(first.waitForExit(10.0), 0);
  }
  ChildOptions options;
  options.stdout_path = log;
  options.environment = {"DULOC_CHILD_TEST=two"};
  ChildProcess second("second", shell("echo $DULOC_CHILD_TEST >&2"), options);
  EXPECT_EQ(second.waitForExit(10.0), 0);
  EXPECT_EQ(second.output(), "one\ntwo\n");
  EXPECT_EQ(second.errors(), second.output());
}

TEST_F(ChildProcessTest, RunsAForkedBodyWithItsReturnValueAsExitCode) {
  ChildProcess child(
      "body", [] { return 7; }, apart());
  EXPECT_EQ(child.waitForExit(10.0), 7);
}

TEST_F(ChildProcessTest, AProgramThatCannotStartThrowsNamingIt) {
  try {
    ChildProcess child("ghost", {(dir_ / "no-such-program").string()}, apart());
    ADD_FAILURE() << "the start should have failed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start ghost"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no-such-program"), std::string::npos) << e.what();
  }
  ChildOptions unwritable = apart();
  unwritable.stdout_path = (dir_ / "missing" / "out").string();
  EXPECT_THROW(ChildProcess("sh", shell("true"), unwritable), std::runtime_error);
}

TEST(RunCommand, CapturesTheOutputAndTheExitCode) {
  const CommandResult apart = runCommand(shell("echo out; echo err >&2; exit 2"));
  EXPECT_EQ(apart.exit_code, 2);
  EXPECT_EQ(apart.out, "out\n");
  EXPECT_EQ(apart.err, "err\n");
  CommandOptions merged;
  merged.merge_stderr = true;
  merged.environment = {"TZ=UTC"};
  const CommandResult both = runCommand(shell("echo $TZ; echo err >&2"), merged);
  EXPECT_EQ(both.exit_code, 0);
  EXPECT_EQ(both.out, "UTC\nerr\n");
  EXPECT_EQ(both.err, "");
}

TEST(RunCommand, StopsAProgramThatOutlivesItsTimeout) {
  CommandOptions options;
  options.timeout_s = 0.2;
  const CommandResult result = runCommand(shell("echo started; exec sleep 30"), options);
  EXPECT_EQ(result.exit_code, -1);
  EXPECT_EQ(result.out, "started\n");
}

}  // namespace
}  // namespace duloc::process
