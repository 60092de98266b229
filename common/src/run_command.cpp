// runCommand: a ChildProcess with its output in two temporary files, read once it has ended.
#include "duloc/common/run_command.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "duloc/common/child_process.hpp"

namespace duloc::process {
namespace {

/// An empty temporary file, removed with this object.
class ScratchFile {
 public:
  ScratchFile() {
    path_ = (std::filesystem::temp_directory_path() / "duloc_command.XXXXXX").string();
    const int fd = ::mkstemp(path_.data());
    if (fd < 0)
      throw std::runtime_error(path_ + ": cannot create a temporary file: " + std::strerror(errno));
    ::close(fd);
  }
  ~ScratchFile() { ::unlink(path_.c_str()); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

CommandResult runCommand(const std::vector<std::string>& argv, const CommandOptions& options) {
  const ScratchFile out;
  const ScratchFile err;
  ChildOptions child_options;
  child_options.stdout_path = out.path();
  child_options.stderr_path = options.merge_stderr ? std::string() : err.path();
  child_options.append = false;
  child_options.environment = options.environment;
  child_options.die_with_parent = true;
  ChildProcess child(argv.empty() ? std::string() : argv[0], argv, child_options);
  CommandResult result;
  if (const auto usage = child.waitFor(options.timeout_s)) {
    result.exit_code = usage->exit_code;
  } else {
    child.stop(2.0);  // exit_code stays -1: it did not end by itself
  }
  result.out = child.output();
  if (!options.merge_stderr) result.err = child.errors();
  return result;
}

}  // namespace duloc::process
