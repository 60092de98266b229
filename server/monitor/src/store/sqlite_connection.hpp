// The monitor store's view of the shared SQLite layer (duloc/common/sqlite.hpp): failures are
// std::runtime_errors that start "monitor database /path/monitor.db: cannot ...".
#pragma once

#include <string>

#include "duloc/common/sqlite.hpp"

namespace duloc::monitor::store {

using Connection = sqlite::Database;
using Statement = sqlite::Statement;
using Transaction = sqlite::Transaction;

/// The options of the monitor's database file (opened read-write, created when missing).
inline Connection::Options connectionOptions() { return {"monitor database ", nullptr}; }

}  // namespace duloc::monitor::store
