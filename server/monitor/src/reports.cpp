// Names of the report enums and the yaw of a pose.
#include "duloc/monitor/reports.hpp"

#include <cmath>

namespace duloc::monitor {

const char* toString(VehicleState state) {
  switch (state) {
    case VehicleState::kInitializing:
      return "INITIALIZING";
    case VehicleState::kTracking:
      return "TRACKING";
    case VehicleState::kDegraded:
      return "DEGRADED";
    case VehicleState::kCvFallback:
      return "CV_FALLBACK";
    case VehicleState::kLost:
      return "LOST";
  }
  return "UNKNOWN";
}

const char* modeName(int mode) {
  switch (mode) {
    case 0:
      return "dual";
    case 1:
      return "lio";
    case 2:
      return "map";
    default:
      return "unknown";
  }
}

double yawOf(const std::array<double, 4>& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

}  // namespace duloc::monitor
