// Retention of the store: rows older than the retention period, then a size guard that deletes
// the oldest poses, events and cleared alerts, in that order (internal to duloc_monitor_store).
#pragma once

#include "duloc/monitor/monitor_store.hpp"
#include "sqlite_connection.hpp"

namespace duloc::monitor::store {

/// The caller holds the connection's lock; runs its own transactions.
RetentionResult applyRetention(Connection& db, StampNs now_ns, const RetentionParams& params);

}  // namespace duloc::monitor::store
