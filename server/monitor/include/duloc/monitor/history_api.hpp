// GET /api/history, free of HTTP: the query parameters read and checked, and the reply's JSON.
// Times in: ISO-8601 UTC ("2024-05-01T12:00:00Z", up to 9 decimals of a second) or integer
// nanoseconds since the Unix epoch; times out: ms since the epoch (`_ms`), as the rest of the
// dashboard feed. Documented in server/monitor/README.md.
#pragma once

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "duloc/monitor/monitor_store.hpp"

namespace duloc::monitor {

constexpr std::size_t kHistoryDefaultLimit = 10000;  ///< rows per list
constexpr std::size_t kHistoryMaxLimit = 100000;

/// A time parameter as ns since the epoch; throws std::invalid_argument naming `what`.
StampNs parseStamp(const std::string& text, const std::string& what);

/// `vehicle` (required), `from` (default: 0), `to` (default: now_ns), `limit` (default
/// kHistoryDefaultLimit, 1..kHistoryMaxLimit). Throws std::invalid_argument saying which
/// parameter is wrong and why (the server answers 400 with it).
HistoryQuery parseHistoryQuery(const std::multimap<std::string, std::string>& params,
                               StampNs now_ns);

/// {"vehicle_id", "from_ms", "to_ms", "limit", "truncated", "events": [...], "alerts": [...],
///  "track": {"t_ms": [...], "x_m": [...], ...}}
nlohmann::json historyJson(const HistoryQuery& query, const VehicleHistory& history);

}  // namespace duloc::monitor
