// Test support of the map-service tests (see map_service_support.hpp).
#include "map_service_support.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "duloc/common/dds_shm_cleanup.hpp"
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

int reserveTestDomain() {
  constexpr int kFirst = 10;
  constexpr int kCount = 220;
  const int start = static_cast<int>(::getpid() % kCount);
  for (int i = 0; i < kCount; ++i) {
    const int domain = kFirst + (start + i) % kCount;
    const std::string path = "/tmp/duloc-test-domain-" + std::to_string(domain) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return domain;  // fd stays open: the reservation
    ::close(fd);
  }
  throw std::runtime_error(
      "no free DDS test domain in 10..229 (every /tmp/duloc-test-domain-N.lock held)");
}

int testDomain() {
  static const int domain = reserveTestDomain();
  return domain;
}

DomainProcesses::DomainProcesses(int domain, fs::path dir, std::vector<std::string> environment)
    : domain_(domain), dir_(std::move(dir)), environment_(std::move(environment)) {}

DomainProcesses::~DomainProcesses() {
  stopAll();
  removeShmFiles();
}

process::ChildProcess& DomainProcesses::spawn(const std::string& name,
                                              std::vector<std::string> argv) {
  argv.insert(argv.end(), {"--domain", std::to_string(domain_)});
  process::ChildOptions options;
  options.stdout_path = (dir_ / (name + ".out")).string();
  options.stderr_path = (dir_ / (name + ".err")).string();
  options.append = false;
  options.environment = environment_;
  options.die_with_parent = true;  // a test binary that crashes must not leave its servers running
  children_.push_back(std::make_unique<process::ChildProcess>(name, argv, options));
  return *children_.back();
}

void DomainProcesses::noteShmFiles(const process::ChildProcess& child) {
  shm_files_.merge(process::ddsFilesMappedBy(child.pid()));
}

void DomainProcesses::stopAll() {
  for (auto& child : children_) {
    if (!child->running()) continue;
    noteShmFiles(*child);
    child->stop(2.0);
  }
}

void DomainProcesses::removeShmFiles() {
  process::removeDdsFiles(shm_files_, domain_);
  shm_files_.clear();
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
