// The messages of a damaged database file in rosbag2's play order, (timestamp, id), from the
// rows the salvage scan could read: each message's data is read by its id, and a message whose
// data cannot be read is reported and passed over.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "salvage_scan.hpp"
#include "sqlite_db.hpp"

namespace duloc::bag::detail {

class SalvageCursor {
 public:
  /// Told of each row whose data fails to read, with SQLite's words.
  using OnUnreadable = std::function<void(const RowKey&, const std::string&)>;
  /// (timestamp, id) of a message, as the play order compares them.
  using Position = std::pair<StampNs, std::int64_t>;

  /// The rows of `topic_ids` (all if empty) among `rows`, from the first one after `after` (all
  /// when nullopt). `db` and `rows` must outlive the cursor. Positions on the first readable one.
  SalvageCursor(SqliteDb& db, const std::vector<RowKey>& rows,
                const std::vector<std::int64_t>& topic_ids, std::optional<Position> after,
                OnUnreadable on_unreadable);

  bool hasRow() const { return current_ != nullptr; }
  const RowKey& row() const { return *current_; }
  /// Valid until advance().
  ByteView data() const { return byteView(blob_.columnBlob(0)); }
  void advance();

 private:
  bool load(const RowKey& row);

  std::vector<const RowKey*> order_;  ///< the selected rows in (timestamp, id) order
  std::size_t next_ = 0;              ///< index in order_ of the row after the current one
  const RowKey* current_ = nullptr;
  SqliteStatement blob_;
  OnUnreadable on_unreadable_;
};

}  // namespace duloc::bag::detail
