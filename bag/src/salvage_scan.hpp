// Reading the rows of a damaged `messages` table around the damage: walks the table by rowid,
// and where SQLite reports a corrupt or missing page, searches for the next readable id and
// reads back down to the damage from there. Only (id, timestamp, topic_id) are read, never the
// data: a message's data is read by id later (SalvageCursor), so a damaged blob costs only itself.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "duloc/bag/bag_damage.hpp"
#include "sqlite_db.hpp"

namespace duloc::bag::detail {

/// One readable row of `messages`, without its data.
struct RowKey {
  std::int64_t id = 0;
  StampNs stamp = 0;  ///< [ns] the row's timestamp (receive time)
  std::int64_t topic_id = 0;
};

struct SalvagedRows {
  std::vector<RowKey> rows;          ///< every readable row, in id order
  std::vector<DamagedRange> ranges;  ///< the runs of ids that could not be read, in id order
  std::string first_error;           ///< SQLite's words for the first damage met; "" if none
};

/// Every readable row of the `messages` table of `db`. A row whose topic id `known_topic`
/// rejects, or whose id breaks the scan's order, is garbage from a damaged page and counted as
/// damage. Errors other than damage (SqliteError::isDamage) are thrown.
SalvagedRows salvageRows(SqliteDb& db, const std::function<bool(std::int64_t)>& known_topic);

}  // namespace duloc::bag::detail
