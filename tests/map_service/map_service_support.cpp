// Test support of the map-service tests (see map_service_support.hpp).
#include "map_service_support.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "duloc/map_tiles/tile_id.hpp"
#include "duloc/map_tiles/tile_store.hpp"

namespace duloc::map_service::testing {

namespace fs = std::filesystem;

TempDir::TempDir(const std::string& name) {
  const auto ns = std::chrono::steady_clock::now().time_since_epoch().count();
  path_ = fs::temp_directory_path() /
          (name + "_" + std::to_string(::getpid()) + "_" + std::to_string(ns));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

namespace {

map_tiles::Tile randomTile(const map_tiles::TileId& id, const SyntheticStoreParams& params,
                           std::uint32_t seed) {
  std::mt19937 rng(seed * 7919u + static_cast<std::uint32_t>(id.ix * 131 + id.iy));
  const auto bounds = map_tiles::tileBounds(id, params.tile_size_m);
  std::uniform_real_distribution<float> ux(static_cast<float>(bounds.min_x),
                                           static_cast<float>(bounds.max_x) - 0.01f);
  std::uniform_real_distribution<float> uy(static_cast<float>(bounds.min_y),
                                           static_cast<float>(bounds.max_y) - 0.01f);
  std::uniform_real_distribution<float> uz(0.0f, 12.0f);
  map_tiles::Tile tile;
  tile.header.map_id = params.map_id;
  tile.header.id = id;
  tile.header.tile_size_m = params.tile_size_m;
  tile.header.voxel_size_m = 1.0;
  tile.points.resize(params.points_per_tile);
  for (auto& p : tile.points) p = {ux(rng), uy(rng), uz(rng), uz(rng)};
  return tile;
}

}  // namespace

map_tiles::Manifest writeSyntheticStore(const fs::path& dir, const SyntheticStoreParams& params) {
  auto store = map_tiles::TileStore::openOrCreate(dir, params.map_id, params.tile_size_m, 1.0);
  for (int ix = 0; ix < params.tiles_x; ++ix) {
    for (int iy = 0; iy < params.tiles_y; ++iy) {
      store.putTile(randomTile({ix, iy}, params, params.seed));
    }
  }
  store.commit();
  return store.manifest();
}

map_tiles::Manifest changeTiles(const fs::path& dir, const std::vector<std::string>& names,
                                const SyntheticStoreParams& params, std::uint32_t seed) {
  auto store = map_tiles::TileStore::open(dir);
  for (const auto& name : names)
    store.putTile(randomTile(map_tiles::parseTileName(name), params, seed));
  store.commit();
  return store.manifest();
}

int testDomain() { return 10 + static_cast<int>(::getpid() % 220); }

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const fs::path& stdout_file,
                           const fs::path& stderr_file)
    : stdout_file_(stdout_file), stderr_file_(stderr_file) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed for " + argv.at(0));
  if (pid_ == 0) {
    // A test binary that crashes must not leave its servers running on the machine.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    const int out = ::open(stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out >= 0) ::dup2(out, 1);
    if (err >= 0) ::dup2(err, 2);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
}

ChildProcess::~ChildProcess() {
  if (!reaped_ && pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status_, 0);
  }
}

bool ChildProcess::running() {
  if (reaped_) return false;
  const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
  if (r == pid_) reaped_ = true;
  return !reaped_;
}

int ChildProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status_, 0);
      reaped_ = true;
      return -1000;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (WIFEXITED(status_)) return WEXITSTATUS(status_);
  return -WTERMSIG(status_);
}

void ChildProcess::signal(int signal_number) {
  if (!reaped_) ::kill(pid_, signal_number);
}

std::set<std::string> ChildProcess::mappedShmFiles() const {
  return testing::mappedShmFiles(std::to_string(pid_));
}

namespace {
std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}
}  // namespace

std::string ChildProcess::output() const { return slurp(stdout_file_); }
std::string ChildProcess::errors() const { return slurp(stderr_file_); }

std::set<std::string> mappedShmFiles(const std::string& pid) {
  std::set<std::string> files;
  std::ifstream maps("/proc/" + pid + "/maps");
  for (std::string line; std::getline(maps, line);) {
    const auto at = line.find("/dev/shm/");
    if (at == std::string::npos) continue;
    std::string path = line.substr(at);
    if (const auto deleted = path.find(" (deleted)"); deleted != std::string::npos)
      path.resize(deleted);
    const std::string name = fs::path(path).filename().string();
    if (name.rfind("fastrtps_", 0) == 0 || name.rfind("fast_datasharing_", 0) == 0)
      files.insert(path);
  }
  return files;
}

std::set<std::string> listShmFiles() {
  std::set<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/dev/shm", ec)) {
    const std::string name = entry.path().filename().string();
    const bool fast = name.rfind("fastrtps_", 0) == 0 || name.rfind("fast_datasharing_", 0) == 0;
    const bool lock = name.size() > 3 && name.compare(name.size() - 3, 3, "_el") == 0;
    if (fast && !lock && name.rfind("fastrtps_port", 0) != 0) files.insert(entry.path().string());
  }
  return files;
}

bool isShmFileMapped(const std::string& path) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string pid = entry.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (mappedShmFiles(pid).count(path) > 0) return true;
  }
  return false;
}

void removeShmFiles(const std::set<std::string>& files, int domain) {
  std::error_code ec;
  for (const auto& file : files) {
    fs::remove(file, ec);
    fs::remove(file + "_el", ec);
  }
  // Port files are named by port, and ports by domain: 7400 + 250 * domain + offset.
  const int first = 7400 + 250 * domain;
  const std::regex port_file(R"((sem\.)?fastrtps_port(\d+)(_el|_mutex)?)");
  for (const auto& entry : fs::directory_iterator("/dev/shm", ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (!std::regex_match(name, m, port_file)) continue;
    const int port = std::stoi(m[2].str());
    if (port >= first && port < first + 250) fs::remove(entry.path(), ec);
  }
}

Rss rssOf(pid_t pid) {
  Rss rss;
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    std::istringstream fields(line);
    std::string key;
    std::uint64_t kb = 0;
    fields >> key >> kb;
    if (key == "VmRSS:") rss.current = kb * 1024;
    if (key == "VmHWM:") rss.peak = kb * 1024;
  }
  return rss;
}

}  // namespace duloc::map_service::testing
