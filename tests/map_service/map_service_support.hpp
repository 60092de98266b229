// Shared by the map-service tests and the benchmark: synthetic tile stores written with the real
// tile store, a DDS domain of the test's own, and the test's child processes on it (duloc_process's
// ChildProcess), whose Fast DDS shared-memory files are removed when they end.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "duloc/common/child_process.hpp"
#include "duloc/map_tiles/manifest.hpp"

namespace duloc::map_service::testing {

/// A unique temporary directory (name + pid + clock), removed with everything in it.
class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct SyntheticStoreParams {
  std::string map_id = "synthetic";
  int tiles_x = 4;                     ///< grid columns 0..tiles_x-1
  int tiles_y = 2;                     ///< grid rows 0..tiles_y-1
  std::size_t points_per_tile = 2000;  ///< ~15 bytes each on disk (random points barely compress)
  double tile_size_m = 50.0;           ///< [m]
  std::uint32_t seed = 1;
};

/// Writes (or re-writes) a store of random-point tiles and commits; returns its manifest.
map_tiles::Manifest writeSyntheticStore(const std::filesystem::path& dir,
                                        const SyntheticStoreParams& params);

/// Changes the content of the named tiles (new random points) and commits: their versions and
/// the manifest version rise, the other tiles keep theirs.
map_tiles::Manifest changeTiles(const std::filesystem::path& dir,
                                const std::vector<std::string>& names,
                                const SyntheticStoreParams& params, std::uint32_t seed);

/// A DDS domain id of this process's own, 10..229: reserved by a lock file in /tmp for the life of
/// the process, so that no other test process on the machine (of this run or another) uses it.
int testDomain();

/// Reserves another domain: an exclusive lock on /tmp/duloc-test-domain-N.lock, held (its
/// descriptor left open) until the process ends. The search starts at a place given by the pid and
/// wraps around 10..229; throws when every domain is held.
int reserveTestDomain();

/// The child processes of one test on its DDS domain: each started with "--domain N" appended
/// and `environment` ("NAME=value") set over this process's, its stdout and stderr in
/// DIR/<name>.out and .err, killed if this process dies. The destructor
/// (or stopAll(), then removeShmFiles()) stops what still runs and removes the Fast DDS files
/// they mapped and the port files of the domain.
class DomainProcesses {
 public:
  DomainProcesses(int domain, std::filesystem::path dir, std::vector<std::string> environment = {});
  ~DomainProcesses();
  DomainProcesses(const DomainProcesses&) = delete;
  DomainProcesses& operator=(const DomainProcesses&) = delete;

  process::ChildProcess& spawn(const std::string& name, std::vector<std::string> argv);
  /// Notes the Fast DDS files `child` maps now, for removal at the end: before a SIGKILL.
  void noteShmFiles(const process::ChildProcess& child);
  /// Stops every child that still runs (SIGTERM, then SIGKILL), its files noted first; their
  /// objects (and output) stay until the destructor.
  void stopAll();
  /// Removes the noted files and the domain's port files: after stopAll(), once this process's
  /// own participants are gone too.
  void removeShmFiles();
  int domain() const { return domain_; }

 private:
  int domain_;
  std::filesystem::path dir_;
  std::vector<std::string> environment_;
  std::vector<std::unique_ptr<process::ChildProcess>> children_;
  std::set<std::string> shm_files_;
};

/// Peak and current resident set size of a process [bytes] from /proc/<pid>/status.
struct Rss {
  std::uint64_t current = 0;
  std::uint64_t peak = 0;
};
Rss rssOf(pid_t pid);

}  // namespace duloc::map_service::testing
