// The shared SQLite layer (see sqlite.hpp).
#include "duloc/common/sqlite.hpp"

#include <fmt/format.h>

#include <utility>

namespace duloc::sqlite {

namespace {

/// What a result code means for a database file, beyond SQLite's own words.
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
    case SQLITE_BUSY:
      return " (locked by another process)";
    case SQLITE_READONLY:
    case SQLITE_PERM:
      return " (no write access to the file or its folder?)";
    case SQLITE_CANTOPEN:
      return " (missing, or no access to the file or its folder?)";
    default:
      return "";
  }
}

[[noreturn]] void throwError(const Failure& failure) { throw Error(failure); }

[[noreturn]] void raise(const Database::Options& options, const std::string& path, int code,
                        const std::string& what, const std::string& sqlite_message,
                        const std::string& reason) {
  const Failure failure{fmt::format("{}{}: cannot {}: {}{} [sqlite code {}]", options.name_prefix,
                                    path, what, sqlite_message, hint(code), code),
                        code, reason.empty() ? sqlite_message : reason};
  (options.thrower ? options.thrower : throwError)(failure);
  throwError(failure);  // a thrower that returned
}

}  // namespace

bool isDamage(int code) {
  const int primary = code & 0xFF;
  return primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB || primary == SQLITE_TOOBIG ||
         code == SQLITE_IOERR_SHORT_READ;
}

Statement::Statement(const Database& database, const std::string& sql, std::string context)
    : database_(&database), context_(context.empty() ? "run '" + sql + "'" : std::move(context)) {
  const int rc = sqlite3_prepare_v2(database.handle(), sql.c_str(), static_cast<int>(sql.size()),
                                    &stmt_, nullptr);
  if (rc != SQLITE_OK) fail(rc, "preparing the statement");
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement::Statement(Statement&& other) noexcept
    : database_(other.database_),
      stmt_(std::exchange(other.stmt_, nullptr)),
      context_(std::move(other.context_)) {}

Statement& Statement::operator=(Statement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(stmt_);
    database_ = other.database_;
    stmt_ = std::exchange(other.stmt_, nullptr);
    context_ = std::move(other.context_);
  }
  return *this;
}

void Statement::fail(int code, const std::string& step) const {
  const std::string message = sqlite3_errmsg(database_->handle());
  database_->fail(code, fmt::format("{} ({})", context_, step),
                  fmt::format("{}: {}", context_, message));
}

Statement& Statement::bindInt64(int index, std::int64_t value) {
  const int rc = sqlite3_bind_int64(stmt_, index, value);
  if (rc != SQLITE_OK) fail(rc, "binding an integer");
  return *this;
}

Statement& Statement::bindReal(int index, double value) {
  const int rc = sqlite3_bind_double(stmt_, index, value);
  if (rc != SQLITE_OK) fail(rc, "binding a number");
  return *this;
}

Statement& Statement::bindText(int index, const std::string& value) {
  const int rc =
      sqlite3_bind_text64(stmt_, index, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8);
  if (rc != SQLITE_OK) fail(rc, "binding text");
  return *this;
}

Statement& Statement::bindBlobNoCopy(int index, const void* data, std::size_t size) {
  // SQLite stores a null pointer as NULL, which a NOT NULL column rejects.
  static const std::uint8_t kEmpty = 0;
  const int rc = sqlite3_bind_blob64(stmt_, index, size == 0 ? &kEmpty : data, size, SQLITE_STATIC);
  if (rc != SQLITE_OK) fail(rc, "binding a blob");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(rc, "executing the statement");
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t Statement::columnInt64(int column) const {
  return sqlite3_column_int64(stmt_, column);
}

double Statement::columnReal(int column) const { return sqlite3_column_double(stmt_, column); }

std::string Statement::columnText(int column) const {
  const auto* text = sqlite3_column_text(stmt_, column);
  const int size = sqlite3_column_bytes(stmt_, column);
  return text ? std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(size))
              : std::string();
}

Blob Statement::columnBlob(int column) const {
  const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, column));
  const int size = sqlite3_column_bytes(stmt_, column);
  return Blob{blob, static_cast<std::size_t>(size)};
}

Database::Database(std::string path, Mode mode, Options options)
    : path_(std::move(path)), options_(std::move(options)) {
  const int flags = mode == Mode::kReadOnly
                        ? SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX
                        : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX;
  const int rc = sqlite3_open_v2(path_.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    raise(options_, path_, rc, "open the database", message, "open the database: " + message);
  }
  sqlite3_extended_result_codes(db_, 1);
}

Database::~Database() { sqlite3_close(db_); }

void Database::fail(int code, const std::string& what, const std::string& reason) const {
  raise(options_, path_, code, what, db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(code), reason);
}

void Database::exec(const std::string& sql) {
  char* error = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error);
  if (rc == SQLITE_OK) return;
  const std::string message = error ? error : sqlite3_errmsg(db_);
  sqlite3_free(error);
  raise(options_, path_, rc, fmt::format("run '{}'", sql), message,
        fmt::format("'{}': {}", sql, message));
}

Statement Database::prepare(const std::string& sql, std::string context) const {
  return Statement(*this, sql, std::move(context));
}

std::int64_t Database::queryInt(const std::string& sql) const {
  Statement statement(*this, sql);
  return statement.step() ? statement.columnInt64(0) : 0;
}

std::string Database::queryText(const std::string& sql) const {
  Statement statement(*this, sql);
  return statement.step() ? statement.columnText(0) : std::string();
}

bool Database::tableExists(const std::string& table) const {
  auto statement = prepare("SELECT count(*) FROM sqlite_master WHERE type='table' AND name=?;",
                           "look up table " + table);
  statement.bindText(1, table);
  return statement.step() && statement.columnInt64(0) > 0;
}

std::vector<std::string> Database::columns(const std::string& table) const {
  // table_info takes no bound parameters; the names passed here are the callers' own constants.
  auto statement = prepare("PRAGMA table_info(" + table + ");", "read columns of " + table);
  std::vector<std::string> names;
  while (statement.step()) names.push_back(statement.columnText(1));
  return names;
}

std::int64_t Database::lastInsertRowId() const { return sqlite3_last_insert_rowid(db_); }

std::int64_t Database::changes() const { return sqlite3_changes64(db_); }

Transaction::Transaction(Database& database) : database_(database) {
  database_.exec("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (!done_) sqlite3_exec(database_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  database_.exec("COMMIT");
  done_ = true;
}

}  // namespace duloc::sqlite
