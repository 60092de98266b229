// Parsing of the scripted fleet's events (see fleet_script_events.hpp).
#include "fleet_script_events.hpp"

#include <sstream>
#include <stdexcept>

namespace duloc::monitor::testing {

namespace {

struct KindName {
  EventKind kind;
  const char* name;
};
constexpr KindName kKinds[] = {
    {EventKind::kStop, "stop"},         {EventKind::kDrift, "drift"},
    {EventKind::kStep, "step"},         {EventKind::kEvidence, "evidence"},
    {EventKind::kLeave, "leave"},       {EventKind::kImu, "imu"},
    {EventKind::kOutdated, "outdated"}, {EventKind::kDuplicate, "duplicate"},
    {EventKind::kMute, "mute"},
};

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, separator)) parts.push_back(part);
  return parts;
}

}  // namespace

const char* toString(EventKind kind) {
  for (const auto& k : kKinds) {
    if (k.kind == kind) return k.name;
  }
  return "?";
}

ScriptEvent parseEvent(const std::string& text) {
  const auto fail = [&text](const std::string& why) {
    return std::invalid_argument("--event '" + text + "': " + why +
                                 " (expected KIND:VEHICLES[:ARG]@SECONDS)");
  };
  const auto at = text.rfind('@');
  if (at == std::string::npos) throw fail("no @time");
  ScriptEvent event;
  try {
    event.at_s = std::stod(text.substr(at + 1));
  } catch (const std::exception&) {
    throw fail("bad time");
  }
  const auto fields = split(text.substr(0, at), ':');
  if (fields.size() < 2 || fields.size() > 3) throw fail("wrong number of fields");
  bool known = false;
  for (const auto& k : kKinds) {
    if (fields[0] == k.name) event.kind = k.kind, known = true;
  }
  if (!known) throw fail("unknown kind " + fields[0]);
  event.vehicles = split(fields[1], ',');
  if (event.vehicles.empty()) throw fail("no vehicle");
  if (fields.size() == 3) event.arg = fields[2];
  const bool needs_arg = event.kind != EventKind::kStop && event.kind != EventKind::kLeave &&
                         event.kind != EventKind::kDuplicate;
  if (needs_arg && event.arg.empty()) throw fail("missing ARG");
  return event;
}

std::string expectedAlertId(const ScriptEvent& event, const std::string& vehicle) {
  switch (event.kind) {
    case EventKind::kStop:
    case EventKind::kMute:
      return "OFFLINE/" + vehicle;
    case EventKind::kDrift:
    case EventKind::kStep:
      return "DRIFT/" + vehicle;
    case EventKind::kEvidence:
      return "MAP_STALE/" + event.arg;
    case EventKind::kLeave:
      return "OUT_OF_MAP/" + vehicle;
    case EventKind::kImu:
      return "SENSOR_FAULT/" + vehicle;
    case EventKind::kOutdated:
      return "MAP_STALE/" + vehicle;
    case EventKind::kDuplicate:
      return "";
  }
  return "";
}

}  // namespace duloc::monitor::testing
