// A thin RAII layer over the SQLite C API, shared by every module that keeps a database file (the
// bag reader and writer, the monitor's store): a connection, its prepared statements and
// transactions. Every failure is raised with the file, what was being done and SQLite's own words
// ("<name>: cannot <context> (<step>): <SQLite's message><hint> [sqlite code N]"), through a
// thrower the owner chooses, so that each module keeps its own exception type.
#pragma once

#include <sqlite3.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace duloc::sqlite {

/// What failed: the full message, SQLite's extended result code, and the reason without the file
/// ("count messages: database disk image is malformed") for reports that name the file already.
struct Failure {
  std::string message;
  int code = 0;
  std::string reason;
};

/// The default exception: a Failure as a std::runtime_error.
class Error : public std::runtime_error {
 public:
  explicit Error(const Failure& failure)
      : std::runtime_error(failure.message), code_(failure.code), reason_(failure.reason) {}
  int code() const { return code_; }
  const std::string& reason() const { return reason_; }

 private:
  int code_;
  std::string reason_;
};

/// Raises a Failure; must not return.
using Thrower = void (*)(const Failure&);

/// Damage inside the file where a statement looked (it may be readable elsewhere): SQLITE_CORRUPT
/// or SQLITE_NOTADB on a page, SQLITE_TOOBIG from a garbage record header claiming a huge value,
/// or a short read of a truncated file.
bool isDamage(int code);

/// A byte range owned by SQLite: valid until the statement's next step(), reset() or destruction.
struct Blob {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
};

class Database;

/// A prepared statement; move-only, finalized on destruction. Parameters count from 1 and columns
/// from 0, as in SQLite.
class Statement {
 public:
  /// `context` says what the statement is for ("read topics"); empty: the SQL text itself.
  Statement(const Database& database, const std::string& sql, std::string context = {});
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bindInt64(int index, std::int64_t value);
  Statement& bindReal(int index, double value);
  Statement& bindText(int index, const std::string& value);
  /// The bytes must stay valid until the next step() or reset() (no copy is made).
  Statement& bindBlobNoCopy(int index, const void* data, std::size_t size);

  /// One step: true when a row is available, false when done.
  bool step();
  /// Runs to completion (a statement without rows), then rewinds for new bindings.
  void run();
  /// Rewinds for another execution and clears the bindings.
  void reset();

  std::int64_t columnInt64(int column) const;
  double columnReal(int column) const;
  std::string columnText(int column) const;
  Blob columnBlob(int column) const;

  const Database& database() const { return *database_; }

 private:
  [[noreturn]] void fail(int code, const std::string& step) const;

  const Database* database_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string context_;
};

/// How a Database names itself and raises its failures.
struct DatabaseOptions {
  /// Put before the path in messages ("monitor database "); empty: the path alone.
  std::string name_prefix;
  /// Raises every failure; null: throw sqlite::Error.
  Thrower thrower = nullptr;
};

/// An open database file.
class Database {
 public:
  enum class Mode { kReadOnly, kCreate };
  using Options = DatabaseOptions;

  Database(std::string path, Mode mode, Options options = {});
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Runs SQL without results (DDL, pragmas that return nothing, BEGIN/COMMIT).
  void exec(const std::string& sql);
  Statement prepare(const std::string& sql, std::string context = {}) const;
  /// The first column of the first row of `sql` as an integer (0 when there is no row).
  std::int64_t queryInt(const std::string& sql) const;
  /// The same as text (empty when there is no row).
  std::string queryText(const std::string& sql) const;

  bool tableExists(const std::string& table) const;
  /// Column names of `table` (one of the caller's own constants), in declaration order; empty if
  /// the table does not exist.
  std::vector<std::string> columns(const std::string& table) const;
  std::int64_t lastInsertRowId() const;
  /// Rows changed by the last INSERT, UPDATE or DELETE.
  std::int64_t changes() const;

  const std::string& path() const { return path_; }
  sqlite3* handle() const { return db_; }
  /// Raises "<name>: cannot <what>: <SQLite's message><hint> [sqlite code N]".
  [[noreturn]] void fail(int code, const std::string& what, const std::string& reason) const;

 private:
  std::string path_;
  Options options_;
  sqlite3* db_ = nullptr;
};

/// BEGIN IMMEDIATE ... COMMIT, rolled back when left without commit().
class Transaction {
 public:
  explicit Transaction(Database& database);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Database& database_;
  bool done_ = false;
};

}  // namespace duloc::sqlite
