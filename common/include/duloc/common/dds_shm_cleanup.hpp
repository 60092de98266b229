// After a fleet run: the Fast DDS shared-memory files its processes may have left in /dev/shm
// (a process killed by SIGKILL cannot remove its segments). Removes only what no live process
// maps: segments created since the run started, and the port files of the run's own domain.
#pragma once

#include <chrono>
#include <cstddef>

namespace duloc::process {

/// Returns how many files it removed.
std::size_t removeStaleDdsFiles(int domain, std::chrono::system_clock::time_point run_start);

}  // namespace duloc::process
