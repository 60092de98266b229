// The bag module's view of the shared SQLite layer (duloc/common/sqlite.hpp): every failure
// becomes a SqliteError, a BagError that names the database file and the statement's purpose.
#pragma once

#include <string>
#include <utility>

#include "duloc/bag/bag_error.hpp"
#include "duloc/bag/bag_types.hpp"
#include "duloc/common/sqlite.hpp"

namespace duloc::bag::detail {

/// A failed SQLite call: the BagError text plus SQLite's extended result code, so that a caller
/// can tell damage inside the file (isDamage) from every other failure.
class SqliteError : public BagError {
 public:
  explicit SqliteError(const sqlite::Failure& failure)
      : BagError(failure.message), code_(failure.code), reason_(failure.reason) {}
  int code() const { return code_; }
  /// What failed in SQLite's words, without the file ("count messages: database disk image is
  /// malformed"), for reports that name the file already.
  const std::string& reason() const { return reason_; }
  /// The database is damaged where this statement looked (sqlite::isDamage), and may be readable
  /// elsewhere.
  bool isDamage() const { return sqlite::isDamage(code_); }

 private:
  int code_;
  std::string reason_;
};

using SqliteStatement = sqlite::Statement;

/// A bag's database file, raising SqliteError.
class SqliteDb : public sqlite::Database {
 public:
  SqliteDb(std::string path, Mode mode);
};

inline ByteView byteView(const sqlite::Blob& blob) { return ByteView(blob.data, blob.size); }

}  // namespace duloc::bag::detail
