// Alert kind names and alert ids.
#include "duloc/monitor/alert.hpp"

#include <array>

#include "duloc/common/enum_names.hpp"

namespace duloc::monitor {

namespace {

// As wire::alertKindName() names msg::AlertKind for the alerts' readers (the monitor core stays
// free of DDS); tests/monitor/test_monitor_wire.cpp checks that both agree.
constexpr std::array<const char*, 5> kNames = {"DRIFT", "MAP_STALE", "OFFLINE", "SENSOR_FAULT",
                                               "OUT_OF_MAP"};
static_assert(kNames.size() == enumCount(AlertKind::kOutOfMap));

}  // namespace

const char* toString(AlertKind kind) { return enumName(kind, kNames, "UNKNOWN"); }

std::optional<AlertKind> alertKindFromName(const std::string& name) {
  return enumFromName<AlertKind>(name, kNames);
}

std::string alertId(AlertKind kind, const std::string& subject) {
  return std::string(toString(kind)) + "/" + subject;
}

}  // namespace duloc::monitor
