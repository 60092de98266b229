// The bag's database files: the shared SQLite layer with BagError failures.
#include "sqlite_db.hpp"

#include <utility>

namespace duloc::bag::detail {

namespace {

[[noreturn]] void throwBagError(const sqlite::Failure& failure) { throw SqliteError(failure); }

}  // namespace

SqliteDb::SqliteDb(std::string path, Mode mode)
    : sqlite::Database(std::move(path), mode, Options{"", &throwBagError}) {}

}  // namespace duloc::bag::detail
