// A thin RAII layer over the SQLite C API for the bag module: every failure becomes a BagError
// that names the database file and the statement's purpose.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "duloc/bag/bag_error.hpp"
#include "duloc/bag/bag_types.hpp"

namespace duloc::bag::detail {

/// A failed SQLite call: the BagError text plus SQLite's extended result code, so that a caller
/// can tell damage inside the file (isDamage) from every other failure.
class SqliteError : public BagError {
 public:
  /// `reason`: what failed in SQLite's words, without the file ("count messages: database disk
  /// image is malformed"), for reports that name the file already.
  SqliteError(const std::string& message, int code, std::string reason)
      : BagError(message), code_(code), reason_(std::move(reason)) {}
  int code() const { return code_; }
  const std::string& reason() const { return reason_; }
  /// SQLITE_CORRUPT or SQLITE_NOTADB on a page, SQLITE_TOOBIG from a garbage record, or a
  /// short read of a truncated file: the database is damaged where this statement looked, and
  /// may be readable elsewhere.
  bool isDamage() const;

 private:
  int code_;
  std::string reason_;
};

/// A prepared statement; move-only, finalized on destruction.
class SqliteStatement {
 public:
  /// `file` and `context` ("read topics") only serve error messages.
  SqliteStatement(sqlite3* db, const std::string& sql, std::string file, std::string context);
  ~SqliteStatement();
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement& operator=(SqliteStatement&& other) noexcept;
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  /// Parameter indices start at 1, as in SQLite.
  void bindInt64(int index, std::int64_t value);
  void bindText(int index, const std::string& value);
  /// The bytes must stay valid until the next step() or reset() (no copy is made).
  void bindBlobNoCopy(int index, ByteView bytes);

  /// Runs one step: true if a row is available, false when done.
  bool step();
  /// Rewinds for another execution with new bindings.
  void reset();

  std::int64_t columnInt64(int column) const;
  std::string columnText(int column) const;
  /// Valid until the next step(), reset() or destruction.
  ByteView columnBlob(int column) const;

 private:
  [[noreturn]] void fail(int code, const std::string& what) const;

  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
  std::string file_;
  std::string context_;
};

/// An open database file.
class SqliteDb {
 public:
  enum class Mode { kReadOnly, kCreate };

  SqliteDb(std::string path, Mode mode);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  /// Runs SQL without results (DDL, pragmas, BEGIN/COMMIT).
  void exec(const std::string& sql);
  /// `context` says what the statement is for ("read topics"), for error messages.
  SqliteStatement prepare(const std::string& sql, const std::string& context);

  bool tableExists(const std::string& table);
  /// Column names of `table`, in declaration order; empty if the table does not exist.
  std::vector<std::string> columns(const std::string& table);
  std::int64_t lastInsertRowId() const;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

}  // namespace duloc::bag::detail
