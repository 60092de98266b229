// Cheap sanity checks of an SQLite file before SQLite opens it, so a garbage .db3 gets a message
// that says so instead of a generic "malformed" deep inside a query, and a truncated one is known
// as such before its first query.
#pragma once

#include <cstdint>
#include <string>

namespace duloc::bag::detail {

/// What the 100-byte header says about the file's size.
struct SqliteFileHeader {
  std::uint64_t page_size = 0;       ///< [bytes]
  std::uint64_t declared_bytes = 0;  ///< [bytes] page count x page size; 0 when not recorded
  std::uint64_t file_bytes = 0;      ///< [bytes] as the file lies on disk

  /// [bytes] cut from the end: the header declares more pages than the file holds (a power
  /// loss, a truncated copy or download); 0 for a whole file.
  std::uint64_t missingBytes() const {
    return declared_bytes > file_bytes ? declared_bytes - file_bytes : 0;
  }
};

/// Throws BagError naming `path` if it is not an SQLite 3 file (bad magic, short header, invalid
/// page size). A truncated file is not an error here: see missingBytes().
SqliteFileHeader checkSqliteFile(const std::string& path);

}  // namespace duloc::bag::detail
