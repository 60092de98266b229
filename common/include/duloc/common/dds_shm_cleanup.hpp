// The Fast DDS shared-memory files in /dev/shm and their removal (a process killed by SIGKILL
// cannot remove its segments): segments fastrtps_<id> and fast_datasharing_*, port files
// fastrtps_port<N> of a domain's ports, each with its companions (<name>_el, <name>_mutex,
// sem.<name>_mutex). One home for the fleet replay's cleanup after a run and the tests' teardown.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <set>
#include <string>

namespace duloc::process {

/// Whether a /dev/shm file name is one of Fast DDS's (fastrtps_*, sem.fastrtps_*,
/// fast_datasharing_*).
bool isDdsShmFile(const std::string& name);

/// Whether it is a port file of `domain` (ports 7400 + 250 * domain + [0, 250)), a companion too.
bool isDdsPortFileOf(const std::string& name, int domain);

/// The Fast DDS /dev/shm files process `pid` maps now (file names).
std::set<std::string> ddsFilesMappedBy(pid_t pid);

/// Removes the files `names` (from ddsFilesMappedBy) with their companions, and every port file of
/// `domain`: for a test's teardown, once every process that used them has ended. Returns how many
/// files it removed.
std::size_t removeDdsFiles(const std::set<std::string>& names, int domain);

/// After a fleet run: the port files of `domain`, and the files created since `run_start`, each
/// only when no live process maps it (nor, for a companion, its segment). Returns how many files
/// it removed.
std::size_t removeStaleDdsFiles(int domain, std::chrono::system_clock::time_point run_start);

}  // namespace duloc::process
