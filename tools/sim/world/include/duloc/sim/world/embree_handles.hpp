// Owning handles for Embree objects (device, scene, geometry) and the device error check, so
// every Embree call site either succeeds or throws with the call named.
#pragma once

#include <embree3/rtcore.h>

#include <memory>
#include <string>
#include <string_view>
#include <type_traits>

namespace duloc::sim::embree {

struct DeviceRelease {
  void operator()(RTCDevice device) const { rtcReleaseDevice(device); }
};
struct SceneRelease {
  void operator()(RTCScene scene) const { rtcReleaseScene(scene); }
};
struct GeometryRelease {
  void operator()(RTCGeometry geometry) const { rtcReleaseGeometry(geometry); }
};

using Device = std::unique_ptr<std::remove_pointer_t<RTCDevice>, DeviceRelease>;
using Scene = std::unique_ptr<std::remove_pointer_t<RTCScene>, SceneRelease>;
using Geometry = std::unique_ptr<std::remove_pointer_t<RTCGeometry>, GeometryRelease>;

/// The last message Embree's error callback reported on a device (kept per device, not global).
struct ErrorLog {
  std::string last_message;
};

/// "RTC_ERROR_INVALID_ARGUMENT" etc.
std::string_view errorName(RTCError error);

/// A device with `config` (e.g. "threads=1"); its error callback writes into `log`, which must
/// outlive the device. Throws std::runtime_error if Embree cannot create it.
Device makeDevice(const std::string& config, ErrorLog& log);

/// Throws std::runtime_error "PortScene: <what>: <error name>: <message>" if the device has an
/// error.
void check(RTCDevice device, const ErrorLog& log, std::string_view what);

}  // namespace duloc::sim::embree
