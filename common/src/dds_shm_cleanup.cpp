// Finding and removing the Fast DDS shared-memory files (see dds_shm_cleanup.hpp).
#include "duloc/common/dds_shm_cleanup.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace duloc::process {

namespace fs = std::filesystem;

namespace {

const fs::path kShm = "/dev/shm";

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() > suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The segment or port file a companion belongs to ("sem.fastrtps_port7411_mutex" ->
/// "fastrtps_port7411"); the name itself when it is not a companion.
std::string ownerOf(std::string name) {
  if (startsWith(name, "sem.")) name.erase(0, 4);
  for (const char* suffix : {"_el", "_mutex"}) {
    if (endsWith(name, suffix))
      return name.substr(0, name.size() - std::char_traits<char>::length(suffix));
  }
  return name;
}

/// Every Fast DDS file some live process maps.
std::set<std::string> mappedByAnyone() {
  std::set<std::string> mapped;
  std::error_code ec;
  for (const auto& process : fs::directory_iterator("/proc", ec)) {
    const std::string pid = process.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    mapped.merge(ddsFilesMappedBy(static_cast<pid_t>(std::stol(pid))));
  }
  return mapped;
}

bool createdSince(const fs::path& path, std::chrono::system_clock::time_point start) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return false;
  return std::chrono::system_clock::from_time_t(info.st_mtime) >= start - std::chrono::seconds(1);
}

bool removeShmFile(const std::string& name) {
  std::error_code ec;
  return fs::remove(kShm / name, ec);
}

}  // namespace

bool isDdsShmFile(const std::string& name) {
  return startsWith(name, "fastrtps_") || startsWith(name, "sem.fastrtps_") ||
         startsWith(name, "fast_datasharing_");
}

bool isDdsPortFileOf(const std::string& name, int domain) {
  static const std::regex port_file(R"((sem\.)?fastrtps_port(\d+)(_el|_mutex)?)");
  std::smatch match;
  if (!std::regex_match(name, match, port_file)) return false;
  const long port = std::stol(match[2].str());
  const long first_port = 7400L + 250L * domain;  // ports, hence port files, are per domain
  return port >= first_port && port < first_port + 250;
}

std::set<std::string> ddsFilesMappedBy(pid_t pid) {
  std::set<std::string> files;
  std::ifstream maps("/proc/" + std::to_string(pid) + "/maps");
  for (std::string line; std::getline(maps, line);) {
    const auto at = line.find("/dev/shm/");
    if (at == std::string::npos) continue;
    std::string path = line.substr(at);
    if (const auto deleted = path.find(" (deleted)"); deleted != std::string::npos)
      path.resize(deleted);
    const std::string name = fs::path(path).filename().string();
    if (isDdsShmFile(name)) files.insert(name);
  }
  return files;
}

std::size_t removeDdsFiles(const std::set<std::string>& names, int domain) {
  std::size_t removed = 0;
  for (const std::string& name : names) {
    for (const std::string& file :
         {name, name + "_el", name + "_mutex", "sem." + name + "_mutex"}) {
      removed += removeShmFile(file) ? 1 : 0;
    }
  }
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(kShm, ec)) {
    const std::string name = entry.path().filename().string();
    if (isDdsPortFileOf(name, domain)) removed += removeShmFile(name) ? 1 : 0;
  }
  return removed;
}

std::size_t removeStaleDdsFiles(int domain, std::chrono::system_clock::time_point run_start) {
  const std::set<std::string> mapped = mappedByAnyone();
  std::size_t removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(kShm, ec)) {
    const std::string name = entry.path().filename().string();
    if (!isDdsShmFile(name) || mapped.count(name) > 0) continue;
    const bool ours = isDdsPortFileOf(name, domain) ||
                      (createdSince(entry.path(), run_start) && mapped.count(ownerOf(name)) == 0);
    if (ours && removeShmFile(name)) ++removed;
  }
  return removed;
}

}  // namespace duloc::process
