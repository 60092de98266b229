// Shared by the map-service tests and the benchmark: synthetic tile stores written with the real
// tile store, a DDS domain of the test's own, child processes with captured output, and removal
// of the Fast DDS shared-memory files those processes (and this one) leave in /dev/shm.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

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

/// A DDS domain id of this process's own (derived from the pid), 10..229.
int testDomain();

/// A child process with stdout and stderr sent to files.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& stdout_file,
               const std::filesystem::path& stderr_file);
  ~ChildProcess();  ///< kills it if still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  /// Exit code, or -signal; -1000 when it did not end within `timeout` (it is then killed).
  int wait(std::chrono::milliseconds timeout);
  void signal(int signal_number);
  /// Fast DDS shared-memory files it has mapped (to remove if it dies without cleaning up).
  std::set<std::string> mappedShmFiles() const;
  std::string output() const;
  std::string errors() const;

 private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
  std::filesystem::path stdout_file_;
  std::filesystem::path stderr_file_;
};

/// Fast DDS /dev/shm files mapped by process `pid` ("self" for this one).
std::set<std::string> mappedShmFiles(const std::string& pid);

/// Fast DDS segment files now in /dev/shm (full paths, without their "_el" lock companions).
std::set<std::string> listShmFiles();

/// True when some live process maps this file.
bool isShmFileMapped(const std::string& path);

/// Removes the given /dev/shm files and the port files of `domain`'s port range, once no process
/// of the test uses them. Call after every process of the test has ended.
void removeShmFiles(const std::set<std::string>& files, int domain);

/// Peak and current resident set size of a process [bytes] from /proc/<pid>/status.
struct Rss {
  std::uint64_t current = 0;
  std::uint64_t peak = 0;
};
Rss rssOf(pid_t pid);

}  // namespace duloc::map_service::testing
