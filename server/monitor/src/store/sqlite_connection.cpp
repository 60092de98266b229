// The monitor store's SQLite layer (see sqlite_connection.hpp).
#include "sqlite_connection.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <utility>

namespace duloc::monitor::store {

namespace {

/// What a result code means for the monitor's database file, beyond SQLite's own words.
const char* hint(int code) {
  switch (code & 0xFF) {
    case SQLITE_CORRUPT:
      return " (the file is damaged: move it away to start a new one)";
    case SQLITE_NOTADB:
      return " (not an SQLite database: another file at this path?)";
    case SQLITE_FULL:
      return " (disk full)";
    case SQLITE_IOERR:
      return " (I/O error)";
    case SQLITE_BUSY:
      return " (locked by another process)";
    case SQLITE_READONLY:
    case SQLITE_PERM:
    case SQLITE_CANTOPEN:
      return " (no write access to the file or its folder?)";
    default:
      return "";
  }
}

}  // namespace

Statement::Statement(const Connection& connection, const char* sql) : connection_(&connection) {
  const int rc = sqlite3_prepare_v2(connection.handle(), sql, -1, &stmt_, nullptr);
  if (rc != SQLITE_OK) connection.fail(rc, fmt::format("prepare '{}'", sql));
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement::Statement(Statement&& other) noexcept
    : connection_(other.connection_), stmt_(std::exchange(other.stmt_, nullptr)) {}

Statement& Statement::bindInt(int index, std::int64_t value) {
  const int rc = sqlite3_bind_int64(stmt_, index, value);
  if (rc != SQLITE_OK) connection_->fail(rc, "bind an integer");
  return *this;
}

Statement& Statement::bindReal(int index, double value) {
  const int rc = sqlite3_bind_double(stmt_, index, value);
  if (rc != SQLITE_OK) connection_->fail(rc, "bind a number");
  return *this;
}

Statement& Statement::bindText(int index, const std::string& value) {
  const int rc =
      sqlite3_bind_text64(stmt_, index, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8);
  if (rc != SQLITE_OK) connection_->fail(rc, "bind text");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  const std::string sql = sqlite3_sql(stmt_);
  sqlite3_reset(stmt_);
  connection_->fail(rc, fmt::format("run '{}'", sql));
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

std::int64_t Statement::integer(int column) const { return sqlite3_column_int64(stmt_, column); }

double Statement::real(int column) const { return sqlite3_column_double(stmt_, column); }

std::string Statement::text(int column) const {
  const auto* text = sqlite3_column_text(stmt_, column);
  const int size = sqlite3_column_bytes(stmt_, column);
  return text ? std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(size))
              : std::string();
}

Connection::Connection(std::string path) : path_(std::move(path)) {
  const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX;
  const int rc = sqlite3_open_v2(path_.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error(
        fmt::format("monitor database {}: cannot open: {}{}", path_, message, hint(rc)));
  }
  sqlite3_extended_result_codes(db_, 1);
}

Connection::~Connection() { sqlite3_close(db_); }

void Connection::fail(int code, const std::string& what) const {
  throw std::runtime_error(
      fmt::format("monitor database {}: cannot {}: {}{} [sqlite code {}]", path_, what,
                  db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(code), hint(code), code));
}

void Connection::exec(const std::string& sql) {
  char* error = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error);
  if (rc == SQLITE_OK) return;
  sqlite3_free(error);
  fail(rc, fmt::format("run '{}'", sql));
}

std::int64_t Connection::queryInt(const std::string& sql) {
  Statement statement(*this, sql.c_str());
  return statement.step() ? statement.integer(0) : 0;
}

std::string Connection::queryText(const std::string& sql) {
  Statement statement(*this, sql.c_str());
  return statement.step() ? statement.text(0) : std::string();
}

std::int64_t Connection::changes() const { return sqlite3_changes64(db_); }

Transaction::Transaction(Connection& connection) : connection_(connection) {
  connection_.exec("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (!done_) sqlite3_exec(connection_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  connection_.exec("COMMIT");
  done_ = true;
}

}  // namespace duloc::monitor::store
