// Reading a damaged file's messages by id in play order (see salvage_cursor.hpp).
#include "salvage_cursor.hpp"

#include <algorithm>

namespace duloc::bag::detail {

SalvageCursor::SalvageCursor(SqliteDb& db, const std::vector<RowKey>& rows,
                             const std::vector<std::int64_t>& topic_ids,
                             std::optional<Position> after, OnUnreadable on_unreadable)
    : blob_(db.prepare("SELECT data FROM messages WHERE id = ?;", "read message data by id")),
      on_unreadable_(std::move(on_unreadable)) {
  for (const RowKey& row : rows) {
    const bool wanted = topic_ids.empty() || std::find(topic_ids.begin(), topic_ids.end(),
                                                       row.topic_id) != topic_ids.end();
    if (wanted && (!after || Position{row.stamp, row.id} > *after)) order_.push_back(&row);
  }
  std::sort(order_.begin(), order_.end(), [](const RowKey* a, const RowKey* b) {
    return Position{a->stamp, a->id} < Position{b->stamp, b->id};
  });
  advance();
}

void SalvageCursor::advance() {
  current_ = nullptr;
  while (next_ < order_.size()) {
    const RowKey& row = *order_[next_++];
    if (load(row)) {
      current_ = &row;
      return;
    }
  }
}

bool SalvageCursor::load(const RowKey& row) {
  blob_.reset();
  blob_.bindInt64(1, row.id);
  try {
    if (blob_.step()) return true;
    on_unreadable_(row, "the row is gone on a second read");
  } catch (const SqliteError& error) {
    if (!error.isDamage()) throw;
    on_unreadable_(row, error.reason());
  }
  return false;
}

}  // namespace duloc::bag::detail
