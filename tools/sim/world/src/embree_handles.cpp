// Embree device creation with a per-device error log, and the error check used after calls.
#include "duloc/sim/world/embree_handles.hpp"

#include <stdexcept>

namespace duloc::sim::embree {
namespace {

void recordError(void* user, RTCError /*code*/, const char* message) {
  static_cast<ErrorLog*>(user)->last_message = message != nullptr ? message : "";
}

}  // namespace

std::string_view errorName(RTCError error) {
  switch (error) {
    case RTC_ERROR_NONE:
      return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN:
      return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION:
      return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED:
      return "RTC_ERROR_CANCELLED";
  }
  return "RTC_ERROR_(unknown code)";
}

Device makeDevice(const std::string& config, ErrorLog& log) {
  Device device(rtcNewDevice(config.c_str()));
  if (!device) {
    throw std::runtime_error("PortScene: rtcNewDevice(\"" + config +
                             "\") failed: " + std::string(errorName(rtcGetDeviceError(nullptr))));
  }
  rtcSetDeviceErrorFunction(device.get(), recordError, &log);
  return device;
}

void check(RTCDevice device, const ErrorLog& log, std::string_view what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error == RTC_ERROR_NONE) return;
  throw std::runtime_error("PortScene: " + std::string(what) +
                           " failed: " + std::string(errorName(error)) +
                           (log.last_message.empty() ? std::string() : ": " + log.last_message));
}

}  // namespace duloc::sim::embree
