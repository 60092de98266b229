// The shared SQLite layer: statements, transactions, and failures that name the file and reach
// the owner's own exception type.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "duloc/common/sqlite.hpp"
#include "scratch_dir.hpp"

namespace duloc::sqlite {
namespace {

struct OwnError {
  Failure failure;
};
[[noreturn]] void throwOwn(const Failure& failure) { throw OwnError{failure}; }

std::string messageOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no sqlite::Error";
  return {};
}

class SqliteTest : public ::testing::Test {
 protected:
  std::string path() const { return (dir_.path() / "test.db").string(); }
  duloc::testing::ScratchDir dir_{"duloc-sqlite"};
};

TEST_F(SqliteTest, RowsWrittenInATransactionAreReadBackWithTheirTypes) {
  Database db(path(), Database::Mode::kCreate);
  db.exec("CREATE TABLE t (id INTEGER PRIMARY KEY, x REAL, name TEXT, data BLOB NOT NULL)");
  const std::vector<std::uint8_t> bytes = {1, 2, 3, 250};
  {
    Transaction transaction(db);
    auto insert = db.prepare("INSERT INTO t (x, name, data) VALUES (?1, ?2, ?3)", "insert");
    insert.bindReal(1, 2.5).bindText(2, "IGV07").bindBlobNoCopy(3, bytes.data(), bytes.size());
    insert.run();
    insert.bindReal(1, -1.0).bindText(2, "").bindBlobNoCopy(3, nullptr, 0);
    insert.run();
    transaction.commit();
  }
  EXPECT_EQ(db.lastInsertRowId(), 2);
  EXPECT_EQ(db.queryInt("SELECT count(*) FROM t"), 2);
  EXPECT_EQ(db.queryText("SELECT name FROM t WHERE id = 1"), "IGV07");
  auto select = db.prepare("SELECT x, data FROM t ORDER BY id");
  ASSERT_TRUE(select.step());
  EXPECT_DOUBLE_EQ(select.columnReal(0), 2.5);
  const Blob blob = select.columnBlob(1);
  EXPECT_EQ(std::vector<std::uint8_t>(blob.data, blob.data + blob.size), bytes);
  ASSERT_TRUE(select.step());
  EXPECT_EQ(select.columnBlob(1).size, 0u);  // an empty blob, not NULL
  EXPECT_FALSE(select.step());
  EXPECT_TRUE(db.tableExists("t"));
  EXPECT_FALSE(db.tableExists("u"));
  EXPECT_EQ(db.columns("t"), (std::vector<std::string>{"id", "x", "name", "data"}));
}

TEST_F(SqliteTest, ATransactionLeftWithoutCommitIsRolledBack) {
  Database db(path(), Database::Mode::kCreate);
  db.exec("CREATE TABLE t (v INTEGER)");
  {
    Transaction transaction(db);
    db.exec("INSERT INTO t VALUES (1)");
    EXPECT_EQ(db.changes(), 1);
  }
  EXPECT_EQ(db.queryInt("SELECT count(*) FROM t"), 0);
}

TEST_F(SqliteTest, AFailureNamesTheFileWhatWasDoneAndSqlitesWords) {
  Database db(path(), Database::Mode::kCreate, {"test database ", nullptr});
  const std::string message = messageOf([&] { db.prepare("SELECT * FROM missing", "read rows"); });
  EXPECT_NE(message.find("test database " + path() + ": cannot read rows"), std::string::npos)
      << message;
  EXPECT_NE(message.find("no such table: missing"), std::string::npos) << message;
  EXPECT_NE(message.find("[sqlite code 1]"), std::string::npos) << message;
}

TEST_F(SqliteTest, AMissingFileOpenedReadOnlyFailsWithAHint) {
  const std::string message = messageOf([&] { Database db(path(), Database::Mode::kReadOnly); });
  EXPECT_NE(message.find(path() + ": cannot open the database"), std::string::npos) << message;
  EXPECT_NE(message.find("missing, or no access"), std::string::npos) << message;
}

TEST_F(SqliteTest, AFileThatIsNotADatabaseIsReportedAsDamageThroughTheOwnersThrower) {
  std::ofstream(path()) << std::string(4096, 'x');
  try {
    Database db(path(), Database::Mode::kReadOnly, {"", &throwOwn});
    db.queryInt("SELECT count(*) FROM sqlite_master");
    FAIL() << "a garbage file was read";
  } catch (const OwnError& e) {
    EXPECT_TRUE(isDamage(e.failure.code)) << e.failure.message;
    EXPECT_NE(e.failure.message.find("(not an SQLite database)"), std::string::npos)
        << e.failure.message;
    EXPECT_EQ(e.failure.message.find(path()), 0u) << e.failure.message;
    EXPECT_EQ(e.failure.reason.find(path()), std::string::npos) << e.failure.reason;
  }
}

TEST(SqliteDamage, OnlyDamageCodesCountAsDamage) {
  EXPECT_TRUE(isDamage(SQLITE_CORRUPT));
  EXPECT_TRUE(isDamage(SQLITE_CORRUPT_INDEX));
  EXPECT_TRUE(isDamage(SQLITE_NOTADB));
  EXPECT_TRUE(isDamage(SQLITE_TOOBIG));
  EXPECT_TRUE(isDamage(SQLITE_IOERR_SHORT_READ));
  EXPECT_FALSE(isDamage(SQLITE_IOERR_WRITE));
  EXPECT_FALSE(isDamage(SQLITE_BUSY));
  EXPECT_FALSE(isDamage(SQLITE_ERROR));
}

}  // namespace
}  // namespace duloc::sqlite
