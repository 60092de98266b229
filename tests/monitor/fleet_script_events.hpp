// The scripted fleet's events (--event KIND:VEHICLES[:ARG]@T) and the alert each one should
// cause at the monitor, parsed from the command line of monitor_fleet_script.
#pragma once

#include <string>
#include <vector>

namespace duloc::monitor::testing {

enum class EventKind {
  kStop,       ///< the vehicles stop publishing, their DDS liveliness too -> OFFLINE/<vehicle>
  kMute,       ///< no samples for ARG s, the DDS writers kept alive (a stuck estimator)
               ///<   -> OFFLINE/<vehicle> only when ARG exceeds the monitor's alive hold
  kDrift,      ///< map_check_offset_m ramps up at ARG m/s     -> DRIFT/<vehicle>
  kStep,       ///< map_check_offset_m jumps to ARG m          -> DRIFT/<vehicle>
  kEvidence,   ///< unexplained change evidence on tile ARG    -> MAP_STALE/<tile>
  kLeave,      ///< the vehicles drive east at 10 m/s           -> OUT_OF_MAP/<vehicle>
  kImu,        ///< the IMU rate drops to ARG Hz               -> SENSOR_FAULT/<vehicle>
  kOutdated,   ///< the vehicles report version 0 of tile ARG  -> MAP_STALE/<vehicle>
  kDuplicate,  ///< a second participant publishes the same ids (no alert: counted)
};

struct ScriptEvent {
  EventKind kind = EventKind::kStop;
  std::vector<std::string> vehicles;
  std::string arg;
  double at_s = 0.0;  ///< [s] after the script's start
};

/// Throws std::invalid_argument naming the text at fault.
ScriptEvent parseEvent(const std::string& text);

/// The alert id the event should raise for `vehicle` ("" for none).
std::string expectedAlertId(const ScriptEvent& event, const std::string& vehicle);

const char* toString(EventKind kind);

}  // namespace duloc::monitor::testing
