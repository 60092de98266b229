// A thin RAII layer over the SQLite C API for the monitor's store: one connection, its prepared
// statements and transactions. Every failure is a std::runtime_error that starts with the file
// ("monitor database /path/monitor.db: cannot ...") and says what SQLite said.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <string>

namespace duloc::monitor::store {

class Connection;

/// A prepared statement; move-only, finalized on destruction. Parameters count from 1 and
/// columns from 0, as in SQLite.
class Statement {
 public:
  Statement(const Connection& connection, const char* sql);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&&) = delete;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bindInt(int index, std::int64_t value);
  Statement& bindReal(int index, double value);
  Statement& bindText(int index, const std::string& value);
  /// One step: true when a row is available, false when done.
  bool step();
  /// Runs to completion (a statement without rows), then rewinds for new bindings.
  void run();
  void reset();

  std::int64_t integer(int column) const;
  double real(int column) const;
  std::string text(int column) const;
  const Connection& connection() const { return *connection_; }

 private:
  const Connection* connection_;
  sqlite3_stmt* stmt_ = nullptr;
};

class Connection {
 public:
  /// Opens (creating it when missing) the database file at `path`.
  explicit Connection(std::string path);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  /// Runs SQL without results (DDL, pragmas that return nothing).
  void exec(const std::string& sql);
  /// The first column of the first row of `sql` as an integer (0 when there is no row).
  std::int64_t queryInt(const std::string& sql);
  std::string queryText(const std::string& sql);
  /// Rows changed by the last INSERT, UPDATE or DELETE.
  std::int64_t changes() const;

  const std::string& path() const { return path_; }
  sqlite3* handle() const { return db_; }
  /// Throws "<file>: cannot <what>: <SQLite's message><hint> [sqlite code N]".
  [[noreturn]] void fail(int code, const std::string& what) const;

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

/// BEGIN IMMEDIATE ... COMMIT, rolled back when left without commit().
class Transaction {
 public:
  explicit Transaction(Connection& connection);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Connection& connection_;
  bool done_ = false;
};

}  // namespace duloc::monitor::store
