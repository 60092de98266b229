// Names of the match modes (see match_mode.hpp).
#include "duloc/core/match_mode.hpp"

#include <array>
#include <stdexcept>

#include "duloc/common/enum_names.hpp"

namespace duloc::core {

namespace {

constexpr std::array<const char*, 3> kNames = {"dual", "lio", "map"};
static_assert(kNames.size() == enumCount(MatchMode::kMap));

}  // namespace

const char* toString(MatchMode mode) { return enumName(mode, kNames, "unknown"); }

MatchMode parseMatchMode(const std::string& name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (name == kNames[i]) return static_cast<MatchMode>(i);
  }
  throw std::invalid_argument("'" + name + "': expected dual, lio or map");
}

}  // namespace duloc::core
