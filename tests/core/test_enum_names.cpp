// The names of the core's enums: every enumerator has one, a value outside reads as unknown,
// and the match mode's names parse back.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "duloc/core/health_state.hpp"
#include "duloc/core/match_mode.hpp"

namespace duloc::core {
namespace {

TEST(EnumNames, HealthStatesHaveTheirNames) {
  EXPECT_STREQ(toString(HealthState::kInitializing), "INITIALIZING");
  EXPECT_STREQ(toString(HealthState::kTracking), "TRACKING");
  EXPECT_STREQ(toString(HealthState::kDegraded), "DEGRADED");
  EXPECT_STREQ(toString(HealthState::kCvFallback), "CV_FALLBACK");
  EXPECT_STREQ(toString(HealthState::kLost), "LOST");
  EXPECT_STREQ(toString(static_cast<HealthState>(5)), "UNKNOWN");
  EXPECT_STREQ(toString(static_cast<HealthState>(-1)), "UNKNOWN");
}

TEST(EnumNames, MatchModeNamesRoundTrip) {
  for (const auto mode : {MatchMode::kDual, MatchMode::kLio, MatchMode::kMap}) {
    EXPECT_EQ(parseMatchMode(toString(mode)), mode);
  }
  EXPECT_STREQ(toString(MatchMode::kLio), "lio");
  EXPECT_STREQ(toString(static_cast<MatchMode>(3)), "unknown");
  EXPECT_THROW(parseMatchMode("Dual"), std::invalid_argument);
  EXPECT_THROW(parseMatchMode("unknown"), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::core
