// The /api/history query and reply (see history_api.hpp).
#include "duloc/monitor/history_api.hpp"

#include <fmt/format.h>

#include <cctype>
#include <regex>
#include <stdexcept>

#include "duloc/monitor/report_check.hpp"
#include "duloc/monitor/snapshot_json.hpp"

namespace duloc::monitor {

namespace {

using nlohmann::json;

/// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
std::int64_t daysFromCivil(std::int64_t y, unsigned m, unsigned d) {
  y -= m <= 2 ? 1 : 0;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

bool allDigits(const std::string& text) {
  if (text.empty() || text.size() > 19) return false;
  for (char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

StampNs parseIso(const std::string& text, const std::string& what) {
  static const std::regex kIso(
      R"(^(\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2}):(\d{2})(?:\.(\d{1,9}))?Z$)");
  std::smatch m;
  if (!std::regex_match(text, m, kIso)) {
    throw std::invalid_argument(
        fmt::format("{}: '{}' is neither ISO-8601 UTC (2024-05-01T12:00:00Z) nor integer "
                    "nanoseconds since the Unix epoch",
                    what, text));
  }
  const auto num = [&m](int i) { return static_cast<unsigned>(std::stoul(m[i].str())); };
  if (num(2) < 1 || num(2) > 12 || num(3) < 1 || num(3) > 31 || num(4) > 23 || num(5) > 59 ||
      num(6) > 60 || std::stol(m[1].str()) < 1970) {
    throw std::invalid_argument(
        fmt::format("{}: '{}' is not a valid UTC time after 1970", what, text));
  }
  std::string fraction = m[7].str();
  fraction.resize(9, '0');
  const std::int64_t days = daysFromCivil(std::stol(m[1].str()), num(2), num(3));
  const std::int64_t seconds = days * 86400 + num(4) * 3600 + num(5) * 60 + num(6);
  return seconds * kNsPerSecond + std::stoll(fraction);
}

const std::string* single(const std::multimap<std::string, std::string>& params,
                          const std::string& key) {
  if (params.count(key) > 1) throw std::invalid_argument(key + ": given more than once");
  const auto it = params.find(key);
  return it == params.end() ? nullptr : &it->second;
}

json eventsJson(const std::vector<FleetEvent>& events) {
  json out = json::array();
  for (const auto& e : events) {
    out.push_back(
        {{"t_ms", e.at_ns / 1'000'000}, {"kind", toString(e.kind)}, {"detail", e.detail}});
  }
  return out;
}

json trackJson(const std::vector<PoseSample>& poses) {
  json t = json::array(), stamp = json::array(), x = json::array(), y = json::array(),
       z = json::array(), yaw = json::array(), speed = json::array(), state = json::array();
  for (const auto& p : poses) {
    t.push_back(p.at_ns / 1'000'000);
    stamp.push_back(p.stamp_ns / 1'000'000);
    x.push_back(p.x_m);
    y.push_back(p.y_m);
    z.push_back(p.z_m);
    yaw.push_back(p.yaw_rad);
    speed.push_back(p.speed_mps);
    state.push_back(toString(p.state));
  }
  return {{"t_ms", t}, {"stamp_ms", stamp}, {"x_m", x},           {"y_m", y},
          {"z_m", z},  {"yaw_rad", yaw},    {"speed_mps", speed}, {"state", state}};
}

}  // namespace

StampNs parseStamp(const std::string& text, const std::string& what) {
  if (!allDigits(text)) return parseIso(text, what);
  try {
    return std::stoll(text);
  } catch (const std::out_of_range&) {
    throw std::invalid_argument(fmt::format("{}: '{}' is out of range", what, text));
  }
}

HistoryQuery parseHistoryQuery(const std::multimap<std::string, std::string>& params,
                               StampNs now_ns) {
  for (const auto& [key, value] : params) {
    if (key != "vehicle" && key != "from" && key != "to" && key != "limit") {
      throw std::invalid_argument(key + ": unknown parameter (vehicle, from, to, limit)");
    }
  }
  HistoryQuery q;
  const auto* vehicle = single(params, "vehicle");
  if (vehicle == nullptr) throw std::invalid_argument("vehicle: required (e.g. vehicle=IGV07)");
  const std::string bad = checkVehicleId(*vehicle);
  if (!bad.empty()) throw std::invalid_argument("vehicle: " + bad);
  q.vehicle_id = *vehicle;
  const auto* from = single(params, "from");
  const auto* to = single(params, "to");
  q.from_ns = from ? parseStamp(*from, "from") : 0;
  q.to_ns = to ? parseStamp(*to, "to") : now_ns;
  if (q.from_ns > q.to_ns) throw std::invalid_argument("from: after to");
  q.limit = kHistoryDefaultLimit;
  if (const auto* limit = single(params, "limit")) {
    if (!allDigits(*limit) || std::stoull(*limit) < 1 || std::stoull(*limit) > kHistoryMaxLimit) {
      throw std::invalid_argument(
          fmt::format("limit: '{}' is not a whole number in 1..{}", *limit, kHistoryMaxLimit));
    }
    q.limit = std::stoull(*limit);
  }
  return q;
}

json historyJson(const HistoryQuery& query, const VehicleHistory& history) {
  json alerts = json::array();
  for (const auto& a : history.alerts) alerts.push_back(alertJson(a));
  return {{"vehicle_id", query.vehicle_id},
          {"from_ms", query.from_ns / 1'000'000},
          {"to_ms", query.to_ns / 1'000'000},
          {"limit", query.limit},
          {"truncated", history.truncated},
          {"events", eventsJson(history.events)},
          {"alerts", alerts},
          {"track", trackJson(history.poses)}};
}

}  // namespace duloc::monitor
