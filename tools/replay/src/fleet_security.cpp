// The fleet replay's DDS-Security material: made once per cache by
// deploy/security/make-fleet-security.sh (idempotent: a later run with more vehicles adds their
// identities, an expired identity is reissued) and handed to every process.
#include <fmt/format.h>

#include "replay_steps.hpp"

namespace duloc::replay {

namespace fs = std::filesystem;

std::string prepareSecurity(const FleetOptions& options, const Toolbox& tools, const Logger& logger,
                            const std::atomic<bool>& stop) {
  if (!options.security) {
    logger.warn(
        "DDS-Security off (--no-security): anyone on the domain reads and writes the fleet");
    return {};
  }
  if (!options.security_dir.empty()) {
    logger.info("DDS-Security material from {}", options.security_dir);
    return fs::absolute(options.security_dir).string();
  }
  const fs::path dir = fs::absolute(cacheRoot(options) / "security");
  logger.info("DDS-Security material in {} (made once, kept)", dir.string());
  runStep("make-fleet-security",
          {"/bin/bash", (tools.source / "deploy/security/make-fleet-security.sh").string(), "--out",
           dir.string(), "--count", fmt::format("{}", options.vehicles)},
          (fs::path(options.out_dir) / "logs" / "security.log").string(), stop);
  return dir.string();
}

}  // namespace duloc::replay
