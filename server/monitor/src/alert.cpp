// Alert kind names and alert ids.
#include "duloc/monitor/alert.hpp"

namespace duloc::monitor {

const char* toString(AlertKind kind) {
  switch (kind) {
    case AlertKind::kDrift:
      return "DRIFT";
    case AlertKind::kMapStale:
      return "MAP_STALE";
    case AlertKind::kOffline:
      return "OFFLINE";
    case AlertKind::kSensorFault:
      return "SENSOR_FAULT";
    case AlertKind::kOutOfMap:
      return "OUT_OF_MAP";
  }
  return "UNKNOWN";
}

std::string alertId(AlertKind kind, const std::string& subject) {
  return std::string(toString(kind)) + "/" + subject;
}

}  // namespace duloc::monitor
