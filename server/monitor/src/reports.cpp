// Names of the report enums (the core's: the reports' states and modes mirror its enums; a writer's
// liveliness) and the yaw of a pose.
#include "duloc/monitor/reports.hpp"

#include <array>
#include <cmath>

#include "duloc/common/enum_names.hpp"
#include "duloc/core/health_state.hpp"
#include "duloc/core/match_mode.hpp"

namespace duloc::monitor {

static_assert(sameValue(VehicleState::kInitializing, core::HealthState::kInitializing));
static_assert(sameValue(VehicleState::kTracking, core::HealthState::kTracking));
static_assert(sameValue(VehicleState::kDegraded, core::HealthState::kDegraded));
static_assert(sameValue(VehicleState::kCvFallback, core::HealthState::kCvFallback));
static_assert(sameValue(VehicleState::kLost, core::HealthState::kLost));
static_assert(static_cast<std::size_t>(kVehicleStateCount) == enumCount(core::HealthState::kLost));
static_assert(static_cast<std::size_t>(kLocalizationModeCount) == enumCount(core::MatchMode::kMap));

const char* toString(VehicleState state) {
  return core::toString(static_cast<core::HealthState>(state));
}

const char* modeName(int mode) { return core::toString(static_cast<core::MatchMode>(mode)); }

const char* toString(WriterLiveliness liveliness) {
  constexpr std::array<const char*, 3> kNames = {"unknown", "alive", "lost"};
  return enumName(liveliness, kNames, "unknown");
}

double yawOf(const std::array<double, 4>& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

}  // namespace duloc::monitor
