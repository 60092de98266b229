// Cheap sanity checks of an SQLite file before SQLite opens it, so a garbage or truncated
// .db3 gets a message that says so instead of a generic "malformed" deep inside a query.
#pragma once

#include <string>

namespace duloc::bag::detail {

/// Throws BagError naming `path` if it is not an SQLite 3 file (bad magic, short header) or if
/// it is shorter than the page count its header declares (a truncated copy or download).
void checkSqliteFile(const std::string& path);

}  // namespace duloc::bag::detail
