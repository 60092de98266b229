// Clean stops of the programs: SIGINT and SIGTERM (and SIGUSR1, the programs' own wake-up) are
// blocked in every thread, so no DDS or HTTP thread is interrupted; one watcher thread takes them
// with sigwait() and calls the role's stop(). main() wakes the watcher with SIGUSR1 when the role
// ended by itself.
#pragma once

#include <signal.h>

namespace duloc {

/// Blocks SIGINT, SIGTERM and SIGUSR1 in the calling thread and every thread it starts later;
/// call it first in main(). Returns the set to sigwait() on.
sigset_t blockStopSignals();

}  // namespace duloc
