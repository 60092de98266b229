// Child processes: started by child_launch.cpp, stopped with escalation, reaped with wait4 usage.
#include "duloc/common/child_process.hpp"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "child_launch.hpp"

namespace duloc::process {
namespace {

ChildOptions appendingTo(const std::string& log_path) {
  ChildOptions options;
  options.stdout_path = log_path;
  return options;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

ChildProcess::ChildProcess(std::string name, const std::vector<std::string>& argv,
                           const ChildOptions& options)
    : name_(std::move(name)), options_(options) {
  pid_ = detail::launchChild(name_, argv, nullptr, options_);
}

ChildProcess::ChildProcess(std::string name, const std::vector<std::string>& argv,
                           const std::string& log_path)
    : ChildProcess(std::move(name), argv, appendingTo(log_path)) {}

ChildProcess::ChildProcess(std::string name, const std::function<int()>& body,
                           const ChildOptions& options)
    : name_(std::move(name)), options_(options) {
  pid_ = detail::launchChild(name_, {}, &body, options_);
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
  u.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  u.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + u.signal;
  usage_ = u;
  return true;
}

bool ChildProcess::running() { return pid_ > 0 && !reap(WNOHANG); }

void ChildProcess::signal(int signal_number) {
  if (running()) ::kill(pid_, signal_number);  // reaped first: never a recycled pid
}

std::optional<ChildUsage> ChildProcess::waitFor(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!reap(WNOHANG)) {
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return usage_;
}

int ChildProcess::waitForExit(double timeout_s) {
  const std::optional<ChildUsage> usage = waitFor(timeout_s);
  return usage ? usage->exit_code : -1;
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
  const std::string text = readText("/proc/" + std::to_string(pid_) + "/stat");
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

std::string ChildProcess::output() const { return readText(options_.stdout_path); }

std::string ChildProcess::errors() const {
  return readText(options_.stderr_path.empty() ? options_.stdout_path : options_.stderr_path);
}

}  // namespace duloc::process
