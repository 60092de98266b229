// A program run to completion with its output captured: what the tests of the command-line
// programs need (exit code, stdout, stderr), without a shell between them and the program.
#pragma once

#include <string>
#include <vector>

namespace duloc::process {

struct CommandResult {
  int exit_code =
      -1;           ///< exit status, 128 + signal, or -1 when it did not end in time (then stopped)
  std::string out;  ///< its stdout (with its stderr, interleaved, when merged)
  std::string err;  ///< its stderr (empty when merged)
};

struct CommandOptions {
  bool merge_stderr = false;             ///< stderr into `out`, as a shell's "2>&1"
  std::vector<std::string> environment;  ///< "NAME=value", set over this process's environment
  double timeout_s = 300.0;              ///< [s] then SIGTERM, and SIGKILL 2 s later
};

/// Runs `argv[0]` (a path) with `argv` and waits for it; the child dies with the calling thread.
/// Throws std::runtime_error naming the program when it cannot be started.
CommandResult runCommand(const std::vector<std::string>& argv, const CommandOptions& options = {});

}  // namespace duloc::process
