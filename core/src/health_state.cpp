// Names of the health states (see health_state.hpp).
#include "duloc/core/health_state.hpp"

#include <array>

#include "duloc/common/enum_names.hpp"

namespace duloc::core {

namespace {

constexpr std::array<const char*, 5> kNames = {"INITIALIZING", "TRACKING", "DEGRADED",
                                               "CV_FALLBACK", "LOST"};
static_assert(kNames.size() == enumCount(HealthState::kLost));

}  // namespace

const char* toString(HealthState state) { return enumName(state, kNames, "UNKNOWN"); }

}  // namespace duloc::core
