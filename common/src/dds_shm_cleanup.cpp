// Removal of the Fast DDS shared-memory files a run left behind.
#include "duloc/common/dds_shm_cleanup.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

namespace duloc::process {

namespace fs = std::filesystem;

namespace {

bool isDdsFile(const std::string& name) {
  return name.rfind("fastrtps_", 0) == 0 || name.rfind("fast_datasharing_", 0) == 0 ||
         name.rfind("sem.fastrtps_", 0) == 0;
}

/// Every /dev/shm file some live process maps.
std::set<std::string> mappedFiles() {
  std::set<std::string> mapped;
  std::error_code ec;
  for (const auto& process : fs::directory_iterator("/proc", ec)) {
    const std::string pid = process.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream maps(process.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      const auto at = line.find("/dev/shm/");
      if (at == std::string::npos) continue;
      std::string path = line.substr(at);
      if (const auto deleted = path.find(" (deleted)"); deleted != std::string::npos) path.resize(deleted);
      mapped.insert(fs::path(path).filename().string());
    }
  }
  return mapped;
}

bool createdSince(const fs::path& path, std::chrono::system_clock::time_point start) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return false;
  return std::chrono::system_clock::from_time_t(info.st_mtime) >= start - std::chrono::seconds(1);
}

}  // namespace

std::size_t removeStaleDdsFiles(int domain, std::chrono::system_clock::time_point run_start) {
  const std::set<std::string> mapped = mappedFiles();
  // Ports, hence port files, are per domain: 7400 + 250 * domain + offset.
  const int first_port = 7400 + 250 * domain;
  const std::regex port_file(R"((sem\.)?fastrtps_port(\d+)(_el|_mutex)?)");
  std::size_t removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/dev/shm", ec)) {
    const std::string name = entry.path().filename().string();
    if (!isDdsFile(name)) continue;
    std::smatch m;
    bool ours = false;
    if (std::regex_match(name, m, port_file)) {
      const int port = std::stoi(m[2].str());
      ours = port >= first_port && port < first_port + 250;
    } else {
      const std::string segment = name.size() > 3 && name.compare(name.size() - 3, 3, "_el") == 0
                                      ? name.substr(0, name.size() - 3)
                                      : name;
      ours = createdSince(entry.path(), run_start) && mapped.count(segment) == 0;
    }
    if (ours && mapped.count(name) == 0 && fs::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

}  // namespace duloc::process
