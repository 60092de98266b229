// One child program (the fleet replay's map server, monitor, agents and simulator; the test
// suites' servers and clients): started with its output in files, in its own process group (a
// Ctrl-C at the terminal reaches the parent, which stops the children in order), stopped with
// SIGTERM and, after a grace period, SIGKILL. Its CPU time and peak RSS come from wait4() when it
// has ended.
#pragma once

#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace duloc::process {

struct ChildUsage {
  double cpu_s = 0.0;  ///< [s] user + system
  double max_rss_mb = 0.0;
  int exit_code = -1;  ///< exit status, or 128 + signal
  int signal = 0;      ///< the signal that ended it; 0 when it exited
};

struct ChildOptions {
  std::string stdout_path = "/dev/null";  ///< its stdout, and its stderr when stderr_path is empty
  std::string stderr_path;
  bool append = true;                    ///< false: the files start empty
  std::vector<std::string> environment;  ///< "NAME=value", set over this process's environment
  /// SIGKILL when the thread that started it ends: a test binary that crashes leaves no servers.
  bool die_with_parent = false;
};

class ChildProcess {
 public:
  /// Starts `argv[0]` (a path) with `argv`. Throws std::runtime_error naming the program when it
  /// cannot be started (no such program, an output file that cannot be opened).
  ChildProcess(std::string name, const std::vector<std::string>& argv, const ChildOptions& options);
  /// The same with stdout and stderr appended to `log_path`.
  ChildProcess(std::string name, const std::vector<std::string>& argv, const std::string& log_path);
  /// Runs `body` in a forked copy of this process; what it returns is the exit code. Only for a
  /// process with one thread (a test): the copy holds only the calling thread.
  ChildProcess(std::string name, const std::function<int()>& body, const ChildOptions& options);
  ~ChildProcess();  ///< stops the child if it still runs
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  /// Whether the child still runs (reaps it when it has ended).
  bool running();
  /// Sends `signal_number` to the child; nothing once it has ended.
  void signal(int signal_number);
  /// SIGTERM, then SIGKILL (to its process group) after `grace_s`; returns the usage. Idempotent.
  ChildUsage stop(double grace_s = 5.0);
  /// Waits up to `timeout_s` for the child to end by itself; nullopt if it still runs.
  std::optional<ChildUsage> waitFor(double timeout_s);
  /// waitFor() as an exit code: exit status or 128 + signal, -1 when it still runs.
  int waitForExit(double timeout_s);
  /// [s] CPU time so far (from /proc while running).
  double cpuSecondsSoFar() const;
  /// What it has written to stdout_path so far (with its stderr when they share the file).
  std::string output() const;
  /// What it has written to stderr so far (its stdout file when they share one).
  std::string errors() const;

 private:
  bool reap(int options);

  std::string name_;
  ChildOptions options_;
  pid_t pid_ = -1;
  std::optional<ChildUsage> usage_;
};

}  // namespace duloc::process
