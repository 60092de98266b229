// Validation of the fleet replay's settings.
#include "duloc/replay/fleet_options.hpp"

#include <cmath>
#include <stdexcept>

#include "duloc/wire/domain.hpp"

namespace duloc::replay {

void FleetOptions::validate() const {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  require(world == "port" || world == "yard", "--world must be port or yard, not '" + world + "'");
  require(
      !realism.empty() &&
          realism.find_first_not_of("abcdefghijklmnopqrstuvwxyz,") == std::string::npos,
      "--realism must be real, ideal or a comma-separated list of sources, not '" + realism + "'");
  require(vehicles >= 1 && vehicles <= 32, "--vehicles must be within 1..32");
  require(std::isfinite(duration_s) && duration_s >= 10.0 && duration_s <= 7200.0,
          "--duration must be 10..7200 s");
  require(changed >= 0.0 && changed <= 1.0, "--changed must be within 0..1");
  require(dynamic >= 0 && dynamic <= 100, "--dynamic must be within 0..100");
  require(!out_dir.empty(), "--out is required");
  require(domain <= wire::kMaxDomainId, "--domain must be within " + wire::domainRangeText());
  require(http_port >= 0 && http_port <= 65535, "--http must be a port 0..65535");
  require(std::isfinite(rate) && rate > 0.0 && rate <= 20.0, "--rate must be within (0, 20]");
  require(start_timeout_s > 0.0, "--start-timeout must be > 0 s");
  require(std::isfinite(agent_stagger_s) && agent_stagger_s >= 0.0 && agent_stagger_s <= 10.0,
          "--agent-stagger must be within 0..10 s");
}

}  // namespace duloc::replay
