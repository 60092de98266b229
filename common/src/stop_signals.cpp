// Blocking of the stop signals for a watcher thread.
#include "duloc/common/stop_signals.hpp"

#include <pthread.h>

namespace duloc {

sigset_t blockStopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR1);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  return set;
}

}  // namespace duloc
