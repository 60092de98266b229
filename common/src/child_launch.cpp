// fork + execve with the child's process group, signal mask, parent-death signal and output files
// set up in between (see child_launch.hpp).
#include "child_launch.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>

extern char** environ;

namespace duloc::process::detail {
namespace {

enum Step : int { kStdin, kStdout, kStderr, kExec };

struct Failure {
  int step = 0;
  int error_number = 0;
};

/// What the child does between fork and exec, prepared before the fork (no allocation after it).
struct Plan {
  std::vector<char*> argv;
  std::vector<char*> envp;
  const char* stdout_path = nullptr;
  const char* stderr_path = nullptr;  ///< nullptr: with stdout
  int output_flags = 0;
  bool die_with_parent = false;
  pid_t parent = 0;
};

const char* stepName(int step) {
  switch (step) {
    case kStdin:
      return "opening /dev/null as stdin";
    case kStdout:
      return "opening its stdout file";
    case kStderr:
      return "opening its stderr file";
    default:
      return "exec";
  }
}

/// This process's environment with `overrides` ("NAME=value") set over it.
std::vector<std::string> environmentWith(const std::vector<std::string>& overrides) {
  std::vector<std::string> entries;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const std::string key = entry.substr(0, entry.find('=') + 1);
    const bool replaced = std::any_of(overrides.begin(), overrides.end(),
                                      [&](const std::string& o) { return o.rfind(key, 0) == 0; });
    if (!replaced) entries.push_back(entry);
  }
  entries.insert(entries.end(), overrides.begin(), overrides.end());
  return entries;
}

std::vector<char*> pointers(const std::vector<std::string>& strings) {
  std::vector<char*> result;
  for (const std::string& s : strings) result.push_back(const_cast<char*>(s.c_str()));
  result.push_back(nullptr);
  return result;
}

[[noreturn]] void fail(int report_fd, int step) {
  const Failure failure{step, errno};
  const ssize_t written = ::write(report_fd, &failure, sizeof failure);
  static_cast<void>(written);
  ::_exit(127);
}

bool openOnto(const char* path, int flags, int target) {
  const int fd = ::open(path, flags, 0644);
  if (fd < 0) return false;
  if (fd == target) return true;
  const bool ok = ::dup2(fd, target) >= 0;
  ::close(fd);
  return ok;
}

[[noreturn]] void runChild(const Plan& plan, int report_fd, const std::function<int()>* body) {
  ::setpgid(0, 0);
  if (plan.die_with_parent) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != plan.parent) ::_exit(127);  // the parent ended before the prctl
  }
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);  // none of the parent's blocked stop signals
  if (!openOnto("/dev/null", O_RDONLY, STDIN_FILENO)) fail(report_fd, kStdin);
  if (!openOnto(plan.stdout_path, plan.output_flags, STDOUT_FILENO)) fail(report_fd, kStdout);
  const bool err_ok = plan.stderr_path == nullptr
                          ? ::dup2(STDOUT_FILENO, STDERR_FILENO) >= 0
                          : openOnto(plan.stderr_path, plan.output_flags, STDERR_FILENO);
  if (!err_ok) fail(report_fd, kStderr);
  if (body != nullptr) {
    ::close(report_fd);
    int code = 1;
    try {
      code = (*body)();
    } catch (...) {
    }
    std::fflush(nullptr);
    ::_exit(code);
  }
  ::execve(plan.argv[0], plan.argv.data(), plan.envp.data());
  fail(report_fd, kExec);
}

/// The child's report through the pipe: its failure before exec, or nullopt when exec closed the
/// pipe (it runs).
std::optional<Failure> readReport(int report_fd) {
  Failure failure;
  ssize_t got = 0;
  do {
    got = ::read(report_fd, &failure, sizeof failure);
  } while (got < 0 && errno == EINTR);
  ::close(report_fd);
  if (got != static_cast<ssize_t>(sizeof failure)) return std::nullopt;
  return failure;
}

}  // namespace

pid_t launchChild(const std::string& name, const std::vector<std::string>& argv,
                  const std::function<int()>* body, const ChildOptions& options) {
  if (body == nullptr && argv.empty()) throw std::runtime_error("child '" + name + "': no program");
  const std::vector<std::string> environment = environmentWith(options.environment);
  Plan plan;
  plan.argv = pointers(argv);
  plan.envp = pointers(environment);
  plan.stdout_path = options.stdout_path.c_str();
  plan.stderr_path = options.stderr_path.empty() ? nullptr : options.stderr_path.c_str();
  plan.output_flags = O_WRONLY | O_CREAT | (options.append ? O_APPEND : O_TRUNC);
  plan.die_with_parent = options.die_with_parent;
  plan.parent = ::getpid();
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0)
    throw std::runtime_error("cannot start " + name + ": pipe: " + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(report[0]);
    runChild(plan, report[1], body);
  }
  const int fork_error = errno;
  ::close(report[1]);
  if (pid < 0) {
    ::close(report[0]);
    throw std::runtime_error("cannot start " + name + ": fork: " + std::strerror(fork_error));
  }
  ::setpgid(pid, pid);  // here too, so that no signal to its group can precede the child's own call
  const std::optional<Failure> failure = readReport(report[0]);
  if (!failure) return pid;
  ::waitpid(pid, nullptr, 0);
  const std::string program = body != nullptr ? name : name + " (" + argv[0] + ")";
  throw std::runtime_error("cannot start " + program + ": " + stepName(failure->step) + ": " +
                           std::strerror(failure->error_number));
}

}  // namespace duloc::process::detail
