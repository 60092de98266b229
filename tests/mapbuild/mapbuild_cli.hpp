// What the duloc-mapbuild end-to-end tests share: running a program with its output captured,
// a scratch survey directory, JSON files.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace duloc::mapbuild::testing {

/// Runs `command` through the shell; returns its exit status, its stdout and stderr in `output`.
inline int runProcess(const std::string& command, std::string* output) {
  namespace fs = std::filesystem;
  const fs::path log =
      fs::temp_directory_path() / ("duloc_mapbuild_run_" + std::to_string(::getpid()) + ".log");
  const int status = std::system((command + " >" + log.string() + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  if (output) *output = text.str();
  fs::remove(log);
  return WEXITSTATUS(status);
}

/// A survey simulated in a temporary directory named after `name` and the process (removed
/// afterwards).
class ScratchSurvey {
 public:
  explicit ScratchSurvey(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir_);
  }
  ~ScratchSurvey() { std::filesystem::remove_all(dir_); }
  ScratchSurvey(const ScratchSurvey&) = delete;
  ScratchSurvey& operator=(const ScratchSurvey&) = delete;
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

inline nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace duloc::mapbuild::testing
