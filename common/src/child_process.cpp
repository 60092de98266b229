// Child processes: posix_spawn with redirected output, stop with escalation, wait4 usage.
#include "duloc/common/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace duloc::process {

ChildProcess::ChildProcess(std::string name, const std::vector<std::string>& argv, const std::string& log_path)
    : name_(std::move(name)) {
  if (argv.empty()) throw std::runtime_error("child '" + name_ + "': no program");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // Its own process group, and none of the signals this process blocks for its watcher thread
  // blocked in the child (a simulator must die of the SIGTERM stop() sends).
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK);
  posix_spawnattr_setpgroup(&attributes, 0);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attributes, &none);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int error = posix_spawn(&pid_, argv[0].c_str(), &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start " + name_ + " (" + argv[0] + "): " + std::strerror(error));
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !usage_) stop(2.0);
}

bool ChildProcess::reap(int options) {
  if (usage_) return true;
  int status = 0;
  rusage usage{};
  const pid_t done = wait4(pid_, &status, options, &usage);
  if (done != pid_) return false;
  ChildUsage u;
  u.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  u.max_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  u.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  usage_ = u;
  return true;
}

bool ChildProcess::running() { return pid_ > 0 && !reap(WNOHANG); }

std::optional<ChildUsage> ChildProcess::waitFor(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!reap(WNOHANG)) {
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return usage_;
}

ChildUsage ChildProcess::stop(double grace_s) {
  if (pid_ <= 0) return {};
  if (!usage_) {
    ::kill(pid_, SIGTERM);
    if (!waitFor(grace_s)) {
      ::kill(-pid_, SIGKILL);  // its whole group
      reap(0);
    }
  }
  return *usage_;
}

double ChildProcess::cpuSecondsSoFar() const {
  if (usage_) return usage_->cpu_s;
  std::ifstream stat("/proc/" + std::to_string(pid_) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14 || i == 15) ticks += std::stod(field);  // utime, stime
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

}  // namespace duloc::process
