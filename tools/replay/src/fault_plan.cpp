// Fault plans: parsing, the default plan, and what each fault means to the simulator and agents.
#include "duloc/replay/fault_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace duloc::replay {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, separator)) parts.push_back(part);
  return parts;
}

double number(const std::string& text, const std::string& item) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value) || value < 0.0) {
    throw std::invalid_argument("fault '" + item + "': '" + text + "' is not a time >= 0 s");
  }
  return value;
}

std::string checkedVehicle(const std::string& id, int vehicles, const std::string& item) {
  for (int v = 1; v <= vehicles; ++v) {
    if (vehicleName(v) == id) return id;
  }
  throw std::invalid_argument(fmt::format("fault '{}': vehicle '{}' is not in the fleet IGV01..{}",
                                          item, id, vehicleName(vehicles)));
}

Fault parseOne(const std::string& item, int vehicles, double duration_s) {
  const std::vector<std::string> p = split(item, ':');
  const auto need = [&](std::size_t n, const char* form) {
    if (p.size() != n) throw std::invalid_argument("fault '" + item + "' must be " + form);
  };
  Fault fault;
  const std::string& kind = p.empty() ? item : p[0];
  if (kind == "imu-dropout" || kind == "lidar-blackout") {
    need(4, (kind + ":IGVnn:START:DURATION").c_str());
    fault.kind = kind == "imu-dropout" ? FaultKind::kImuDropout : FaultKind::kLidarBlackout;
    fault.vehicle = checkedVehicle(p[1], vehicles, item);
    fault.start_s = number(p[2], item);
    fault.duration_s = number(p[3], item);
    if (fault.duration_s <= 0.0)
      throw std::invalid_argument("fault '" + item + "': DURATION must be > 0 s");
  } else if (kind == "drift") {
    need(2, "drift:IGVnn");
    fault.kind = FaultKind::kDrift;
    fault.vehicle = checkedVehicle(p[1], vehicles, item);
  } else if (kind == "silent") {
    need(3, "silent:IGVnn:START");
    fault.kind = FaultKind::kSilent;
    fault.vehicle = checkedVehicle(p[1], vehicles, item);
    fault.start_s = number(p[2], item);
  } else if (kind == "server-restart") {
    if (p.size() != 2 && p.size() != 3)
      throw std::invalid_argument("fault '" + item + "' must be server-restart:START[:DOWN]");
    fault.kind = FaultKind::kServerRestart;
    fault.start_s = number(p[1], item);
    fault.duration_s = p.size() == 3 ? number(p[2], item) : 3.0;
  } else {
    throw std::invalid_argument(
        "fault '" + item +
        "': unknown kind (imu-dropout, lidar-blackout, drift, silent, server-restart)");
  }
  if (fault.start_s >= duration_s) {
    throw std::invalid_argument(fmt::format("fault '{}' starts at {} s, after the {} s drive", item,
                                            fault.start_s, duration_s));
  }
  return fault;
}

}  // namespace

const char* toString(FaultKind kind) {
  switch (kind) {
    case FaultKind::kImuDropout:
      return "imu-dropout";
    case FaultKind::kLidarBlackout:
      return "lidar-blackout";
    case FaultKind::kDrift:
      return "drift";
    case FaultKind::kSilent:
      return "silent";
    case FaultKind::kServerRestart:
      return "server-restart";
  }
  return "?";
}

std::string Fault::label() const {
  switch (kind) {
    case FaultKind::kDrift:
      return fmt::format("drift:{}", vehicle);
    case FaultKind::kSilent:
      return fmt::format("silent:{}:{:g}", vehicle, start_s);
    case FaultKind::kServerRestart:
      return fmt::format("server-restart:{:g}:{:g}", start_s, duration_s);
    default:
      return fmt::format("{}:{}:{:g}:{:g}", toString(kind), vehicle, start_s, duration_s);
  }
}

std::string vehicleName(int index_from_one) { return fmt::format("IGV{:02d}", index_from_one); }

FaultPlan FaultPlan::parse(const std::string& spec, int vehicles, double duration_s) {
  if (spec == "default") return defaults(vehicles, duration_s);
  FaultPlan plan;
  if (spec.empty() || spec == "none") return plan;
  for (const std::string& item : split(spec, ',')) {
    if (!item.empty()) plan.faults.push_back(parseOne(item, vehicles, duration_s));
  }
  return plan;
}

FaultPlan FaultPlan::defaults(int vehicles, double duration_s) {
  FaultPlan plan;
  const auto at = [duration_s](double share) { return std::round(share * duration_s); };
  if (vehicles >= 2) plan.faults.push_back({FaultKind::kImuDropout, "IGV02", at(0.25), 5.0});
  if (vehicles >= 3) plan.faults.push_back({FaultKind::kLidarBlackout, "IGV03", at(0.45), 8.0});
  if (vehicles >= 4) plan.faults.push_back({FaultKind::kDrift, "IGV04", 0.0, 0.0});
  if (vehicles >= 2) plan.faults.push_back({FaultKind::kSilent, "IGV02", at(0.8), 0.0});
  plan.faults.push_back({FaultKind::kServerRestart, "", at(0.55), 3.0});
  return plan;
}

std::vector<std::string> FaultPlan::simulatorArguments() const {
  std::vector<std::string> args;
  for (const Fault& f : faults) {
    if (f.kind != FaultKind::kImuDropout && f.kind != FaultKind::kLidarBlackout) continue;
    args.push_back("--vehicle-fault");
    args.push_back(fmt::format("{}:{}:{:g}:{:g}", f.vehicle,
                               f.kind == FaultKind::kImuDropout ? "imu-dropout" : "lidar-dropout",
                               f.start_s, f.duration_s));
  }
  return args;
}

std::vector<std::string> FaultPlan::agentArguments(const std::string& vehicle) const {
  std::vector<std::string> args;
  for (const Fault& f : faults) {
    if (f.vehicle != vehicle) continue;
    if (f.kind == FaultKind::kDrift) {
      args.insert(args.end(), {"--mode", "lio"});
    } else if (f.kind == FaultKind::kSilent) {
      args.insert(args.end(), {"--fault", fmt::format("silent-after:{:g}", f.start_s)});
    }
  }
  return args;
}

std::optional<Fault> FaultPlan::serverRestart() const {
  for (const Fault& f : faults) {
    if (f.kind == FaultKind::kServerRestart) return f;
  }
  return std::nullopt;
}

std::vector<std::string> FaultPlan::healthyVehicles(int vehicles) const {
  std::vector<std::string> healthy;
  for (int v = 1; v <= vehicles; ++v) {
    const std::string id = vehicleName(v);
    const bool touched = std::any_of(faults.begin(), faults.end(),
                                     [&id](const Fault& f) { return f.vehicle == id; });
    if (!touched) healthy.push_back(id);
  }
  return healthy;
}

}  // namespace duloc::replay
