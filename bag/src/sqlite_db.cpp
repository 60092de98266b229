// SQLite RAII wrapper: errors carry the file path, the statement's purpose and SQLite's text.
#include "sqlite_db.hpp"

#include <fmt/format.h>

#include <utility>

#include "duloc/bag/bag_error.hpp"

namespace duloc::bag::detail {

namespace {

/// What an SQLite result code means for a bag file, beyond SQLite's own words.
const char* hint(int code) {
  switch (code & 0xFF) {
    case SQLITE_CORRUPT:
      return " (the file is damaged)";
    case SQLITE_NOTADB:
      return " (not an SQLite database)";
    case SQLITE_FULL:
      return " (disk full)";
    case SQLITE_IOERR:
      return " (I/O error)";
    default:
      return "";
  }
}

}  // namespace

bool SqliteError::isDamage() const {
  const int primary = code_ & 0xFF;
  // SQLITE_TOOBIG on reading: a garbage record header that claims a huge value.
  return primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB || primary == SQLITE_TOOBIG ||
         code_ == SQLITE_IOERR_SHORT_READ;
}

SqliteStatement::SqliteStatement(sqlite3* db, const std::string& sql, std::string file,
                                 std::string context)
    : db_(db), file_(std::move(file)), context_(std::move(context)) {
  const int rc =
      sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size()), &stmt_, nullptr);
  if (rc != SQLITE_OK) fail(rc, "preparing the statement");
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : db_(other.db_),
      stmt_(std::exchange(other.stmt_, nullptr)),
      file_(std::move(other.file_)),
      context_(std::move(other.context_)) {}

SqliteStatement& SqliteStatement::operator=(SqliteStatement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(stmt_);
    db_ = other.db_;
    stmt_ = std::exchange(other.stmt_, nullptr);
    file_ = std::move(other.file_);
    context_ = std::move(other.context_);
  }
  return *this;
}

void SqliteStatement::fail(int code, const std::string& what) const {
  const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(code);
  throw SqliteError(fmt::format("{}: cannot {} ({}): {}{} [sqlite code {}]", file_, context_, what,
                                message, hint(code), code),
                    code, fmt::format("{}: {}", context_, message));
}

void SqliteStatement::bindInt64(int index, std::int64_t value) {
  const int rc = sqlite3_bind_int64(stmt_, index, value);
  if (rc != SQLITE_OK) fail(rc, "binding an integer");
}

void SqliteStatement::bindText(int index, const std::string& value) {
  const int rc =
      sqlite3_bind_text64(stmt_, index, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8);
  if (rc != SQLITE_OK) fail(rc, "binding text");
}

void SqliteStatement::bindBlobNoCopy(int index, ByteView bytes) {
  // SQLite stores a null pointer as NULL, which the NOT NULL data column rejects.
  static const std::uint8_t kEmpty = 0;
  const void* data = bytes.size == 0 ? &kEmpty : bytes.data;
  const int rc = sqlite3_bind_blob64(stmt_, index, data, bytes.size, SQLITE_STATIC);
  if (rc != SQLITE_OK) fail(rc, "binding a blob");
}

bool SqliteStatement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(rc, "executing the statement");
}

void SqliteStatement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t SqliteStatement::columnInt64(int column) const {
  return sqlite3_column_int64(stmt_, column);
}

std::string SqliteStatement::columnText(int column) const {
  const auto* text = sqlite3_column_text(stmt_, column);
  const int size = sqlite3_column_bytes(stmt_, column);
  return text ? std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(size))
              : std::string();
}

ByteView SqliteStatement::columnBlob(int column) const {
  const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, column));
  const int size = sqlite3_column_bytes(stmt_, column);
  return ByteView(blob, static_cast<std::size_t>(size));
}

SqliteDb::SqliteDb(std::string path, Mode mode) : path_(std::move(path)) {
  const int flags = mode == Mode::kReadOnly
                        ? SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX
                        : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX;
  const int rc = sqlite3_open_v2(path_.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw BagError(fmt::format("{}: cannot open database: {}", path_, message));
  }
  sqlite3_extended_result_codes(db_, 1);
}

SqliteDb::~SqliteDb() { sqlite3_close(db_); }

void SqliteDb::exec(const std::string& sql) {
  char* error = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error);
  if (rc != SQLITE_OK) {
    const std::string message = error ? error : sqlite3_errmsg(db_);
    sqlite3_free(error);
    throw SqliteError(
        fmt::format("{}: '{}' failed: {}{} [sqlite code {}]", path_, sql, message, hint(rc), rc),
        rc, fmt::format("'{}': {}", sql, message));
  }
}

SqliteStatement SqliteDb::prepare(const std::string& sql, const std::string& context) {
  return SqliteStatement(db_, sql, path_, context);
}

bool SqliteDb::tableExists(const std::string& table) {
  auto statement = prepare("SELECT count(*) FROM sqlite_master WHERE type='table' AND name=?;",
                           "look up table " + table);
  statement.bindText(1, table);
  return statement.step() && statement.columnInt64(0) > 0;
}

std::vector<std::string> SqliteDb::columns(const std::string& table) {
  // table_info takes no bound parameters; the names passed here are our own constants.
  auto statement = prepare("PRAGMA table_info(" + table + ");", "read columns of " + table);
  std::vector<std::string> names;
  while (statement.step()) names.push_back(statement.columnText(1));
  return names;
}

std::int64_t SqliteDb::lastInsertRowId() const { return sqlite3_last_insert_rowid(db_); }

}  // namespace duloc::bag::detail
