// One child program (for the fleet replay: map server, monitor, an agent, the simulator): started
// with its output in a log file, in its own process group (a Ctrl-C at the terminal reaches the
// replay, which stops the children in order), stopped with SIGTERM and, after a grace period,
// SIGKILL. Its CPU time and peak RSS come from wait4() when it has ended.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace duloc::process {

struct ChildUsage {
  double cpu_s = 0.0;     ///< [s] user + system
  double max_rss_mb = 0.0;
  int exit_code = -1;     ///< exit status, or 128 + signal
};

class ChildProcess {
 public:
  /// Starts `argv[0]` (a path) with `argv`; stdout and stderr go to `log_path` (appended).
  /// Throws std::runtime_error naming the program when it cannot be started.
  ChildProcess(std::string name, const std::vector<std::string>& argv, const std::string& log_path);
  ~ChildProcess();  ///< stops the child if it still runs
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  /// Whether the child still runs (reaps it when it has ended).
  bool running();
  /// SIGTERM, then SIGKILL after `grace_s`; returns the usage. Idempotent.
  ChildUsage stop(double grace_s = 5.0);
  /// Waits up to `timeout_s` for the child to end by itself; nullopt if it still runs.
  std::optional<ChildUsage> waitFor(double timeout_s);
  /// [s] CPU time so far (from /proc while running).
  double cpuSecondsSoFar() const;

 private:
  bool reap(int options);

  std::string name_;
  pid_t pid_ = -1;
  std::optional<ChildUsage> usage_;
};

}  // namespace duloc::process
