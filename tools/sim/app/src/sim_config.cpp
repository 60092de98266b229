// Validation and parsing of the simulator's run configuration.
#include "duloc/sim/sim_config.hpp"

#include <fmt/format.h>

#include <array>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace duloc::sim {

TimeWindow parseTimeWindow(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    throw std::invalid_argument("time window '" + text + "' must be START:DURATION in seconds");
  }
  TimeWindow window;
  try {
    std::size_t used = 0;
    const std::string start = text.substr(0, colon);
    const std::string duration = text.substr(colon + 1);
    window.start_s = std::stod(start, &used);
    if (used != start.size()) throw std::invalid_argument("trailing text");
    window.duration_s = std::stod(duration, &used);
    if (used != duration.size()) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw std::invalid_argument("time window '" + text + "' must be START:DURATION in seconds");
  }
  if (!(window.start_s >= 0.0) || !(window.duration_s > 0.0) || !std::isfinite(window.start_s) ||
      !std::isfinite(window.duration_s)) {
    throw std::invalid_argument("time window '" + text + "': START must be >= 0 and DURATION > 0");
  }
  return window;
}

VehicleFault parseVehicleFault(const std::string& text) {
  const std::string usage =
      "vehicle fault '" + text +
      "' must be IGVnn:imu-dropout:START:DURATION or IGVnn:lidar-dropout:START:DURATION";
  const auto first = text.find(':');
  const auto second = first == std::string::npos ? first : text.find(':', first + 1);
  if (second == std::string::npos) throw std::invalid_argument(usage);
  const std::string id = text.substr(0, first);
  const std::string kind = text.substr(first + 1, second - first - 1);
  VehicleFault fault;
  if (id.size() != 5 || id.rfind("IGV", 0) != 0 ||
      !std::isdigit(static_cast<unsigned char>(id[3])) ||
      !std::isdigit(static_cast<unsigned char>(id[4])) || std::stoi(id.substr(3)) < 1) {
    throw std::invalid_argument(usage);
  }
  fault.vehicle = std::stoi(id.substr(3)) - 1;
  if (kind == "imu-dropout") {
    fault.imu = true;
  } else if (kind == "lidar-dropout") {
    fault.imu = false;
  } else {
    throw std::invalid_argument(usage);
  }
  fault.window = parseTimeWindow(text.substr(second + 1));
  return fault;
}

RealismSources RealismSources::ideal() {
  RealismSources none;
  none.calibration = none.clocks = none.lidar = none.imu = none.vehicle = none.survey = none.port =
      false;
  return none;
}

namespace {
using SourceFlag = bool RealismSources::*;
constexpr std::array<std::pair<const char*, SourceFlag>, 7> kRealismSources = {{
    {"calibration", &RealismSources::calibration},
    {"clocks", &RealismSources::clocks},
    {"lidar", &RealismSources::lidar},
    {"imu", &RealismSources::imu},
    {"vehicle", &RealismSources::vehicle},
    {"survey", &RealismSources::survey},
    {"port", &RealismSources::port},
}};
}  // namespace

bool RealismSources::anyOn() const {
  for (const auto& [name, flag] : kRealismSources) {
    if (this->*flag) return true;
  }
  return false;
}

std::string RealismSources::names() const {
  std::string out;
  for (const auto& [name, flag] : kRealismSources) {
    if (!(this->*flag)) continue;
    if (!out.empty()) out += ',';
    out += name;
  }
  return out.empty() ? "none" : out;
}

RealismSources parseRealism(const std::string& text) {
  if (text == "real") return RealismSources::real();
  if (text == "ideal") return RealismSources::ideal();
  RealismSources sources = RealismSources::ideal();
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string name = text.substr(begin, end - begin);
    bool known = false;
    for (const auto& [source, flag] : kRealismSources) {
      if (name == source) {
        sources.*flag = true;
        known = true;
      }
    }
    if (!known) {
      throw std::invalid_argument(
          "realism '" + text + "': unknown source '" + name +
          "' (expected real, ideal or a list of calibration, clocks, lidar, imu, vehicle, "
          "survey, port)");
    }
    begin = end + 1;
  }
  return sources;
}

void SimConfig::validate() const {
  if (world != "yard" && world != "port") {
    throw std::invalid_argument("world '" + world + "' is unknown (expected yard or port)");
  }
  if (vehicles < 1 || vehicles > 99) {
    throw std::invalid_argument(fmt::format("vehicles = {} must be within 1..99", vehicles));
  }
  for (const VehicleFault& fault : vehicle_faults) {
    if (fault.vehicle < 0 || fault.vehicle >= vehicles) {
      throw std::invalid_argument(fmt::format("a fault names {}, but the fleet is IGV01..{}",
                                              vehicleId(fault.vehicle + 1), vehicleId(vehicles)));
    }
  }
  if (!(duration_s > 0.0) || duration_s > 24.0 * 3600.0) {
    throw std::invalid_argument(
        fmt::format("duration = {} s must be within (0, 86400]", duration_s));
  }
  if (!(changed_fraction >= 0.0 && changed_fraction <= 1.0)) {
    throw std::invalid_argument(
        fmt::format("changed = {} must be within [0, 1]", changed_fraction));
  }
  if (dynamic_objects < 0 || dynamic_objects > 500) {
    throw std::invalid_argument(fmt::format("dynamic = {} must be within 0..500", dynamic_objects));
  }
  if (!(survey_sweep_rate_hz > 0.0 && survey_sweep_rate_hz <= 10.0)) {
    throw std::invalid_argument(
        fmt::format("survey sweep rate = {} Hz must be within (0, 10]", survey_sweep_rate_hz));
  }
  if (faults.dead_lidar_head < -1 || faults.dead_lidar_head > 1) {
    throw std::invalid_argument(fmt::format(
        "dead LiDAR head = {} must be 0 (front left) or 1 (rear right)", faults.dead_lidar_head));
  }
  if (!(faults.imu_jitter_sigma_s >= 0.0 && faults.imu_jitter_sigma_s < 0.05)) {
    throw std::invalid_argument(
        fmt::format("IMU jitter = {} s must be within [0, 0.05)", faults.imu_jitter_sigma_s));
  }
  if (out_dir.empty()) throw std::invalid_argument("an output directory (--out) is required");
}

std::uint64_t SimConfig::effectiveDaySeed() const {
  if (day_seed != 0) return day_seed;
  // Distinct from the world seed, but fixed by it, so a drive is reproducible from --seed alone.
  return seed * 0x9e3779b97f4a7c15ULL + (day == SimDay::kSurvey ? 1U : 2U);
}

std::string vehicleId(int index_from_one) { return fmt::format("IGV{:02d}", index_from_one); }

}  // namespace duloc::sim
