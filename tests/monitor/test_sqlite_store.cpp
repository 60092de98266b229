// The SQLite MonitorStore on real files in a temporary folder: a round trip of alerts, events
// and poses across a reopen, the history query's range and limit, retention by age (exactly the
// old rows) and by size (the oldest poses first), and the clear errors for a damaged file, a
// foreign file, another program's database and another schema version.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>

#include "duloc/monitor/sqlite_monitor_store.hpp"
#include "map_service_support.hpp"
#include "monitor_test_support.hpp"

namespace duloc::monitor {
namespace {

namespace fs = std::filesystem;
using testing::activeAlert;

constexpr StampNs kT0 = 1'700'000'000 * kNsPerSecond;

Alert cleared(Alert a, StampNs at_ns, std::string message) {
  a.active = false;
  a.cleared_ns = at_ns;
  a.message = std::move(message);
  return a;
}

PoseSample pose(const std::string& vehicle, StampNs at_ns, double x) {
  PoseSample p;
  p.at_ns = at_ns;
  p.stamp_ns = at_ns - 5;
  p.vehicle_id = vehicle;
  p.x_m = x;
  p.y_m = 2.0;
  p.yaw_rad = 0.25;
  p.state = VehicleState::kTracking;
  return p;
}

/// Poses of `vehicle` once a second from `from_s` to `to_s` after kT0.
FleetRecord track(const std::string& vehicle, int from_s, int to_s) {
  FleetRecord r;
  for (int s = from_s; s < to_s; ++s) {
    r.poses.push_back(pose(vehicle, kT0 + s * kNsPerSecond, s));
  }
  return r;
}

class SqliteStoreTest : public ::testing::Test {
 protected:
  map_service::testing::TempDir dir_{"sqlite_store"};
  std::string path_ = (dir_.path() / "monitor.db").string();
};

TEST_F(SqliteStoreTest, AlertsEventsAndPosesSurviveAReopen) {
  const auto drift = activeAlert(AlertKind::kDrift, "IGV03", kT0 + 10, "offset 0.6 m");
  const auto offline = activeAlert(AlertKind::kOffline, "IGV02", kT0 + 20, "no pose for 1.1 s");
  {
    auto store = openSqliteStore(path_);
    FleetRecord first = track("IGV02", 0, 5);
    first.alerts = {drift, offline};
    first.events = {{kT0 + 1, "IGV02", FleetEventKind::kSeen, "first report"},
                    {kT0 + 20, "IGV02", FleetEventKind::kOffline, "no pose for 1.1 s"}};
    store->append(first);
    FleetRecord second;
    second.alerts = {cleared(drift, kT0 + 30, "cleared: offset back to 0.1 m")};
    store->append(second);
  }
  auto store = openSqliteStore(path_);
  const auto state = store->load(100);
  ASSERT_EQ(state.alerts.active.size(), 1u);
  EXPECT_EQ(state.alerts.active[0].alert_id, "OFFLINE/IGV02");
  EXPECT_EQ(state.alerts.active[0].raised_ns, kT0 + 20);
  EXPECT_EQ(state.alerts.active[0].message, "no pose for 1.1 s");
  ASSERT_EQ(state.alerts.cleared.size(), 1u);
  const auto& c = state.alerts.cleared[0];
  EXPECT_EQ(c.alert_id, "DRIFT/IGV03");
  EXPECT_EQ(c.kind, AlertKind::kDrift);
  EXPECT_FALSE(c.active);
  EXPECT_EQ(c.raised_ns, kT0 + 10);
  EXPECT_EQ(c.cleared_ns, kT0 + 30);
  EXPECT_DOUBLE_EQ(c.value, 1.5);
  EXPECT_EQ(c.message, "cleared: offset back to 0.1 m");
  EXPECT_EQ(state.counts.alerts, 2u);
  EXPECT_EQ(state.counts.active_alerts, 1u);
  EXPECT_EQ(state.counts.events, 2u);
  EXPECT_EQ(state.counts.poses, 5u);
  EXPECT_EQ(state.counts.vehicles, 1u);

  const auto h = store->history({"IGV02", kT0, kT0 + 3 * kNsPerSecond, 100});
  ASSERT_EQ(h.poses.size(), 4u);  // 0, 1, 2 and 3 s: the range is closed
  EXPECT_EQ(h.poses[3].at_ns, kT0 + 3 * kNsPerSecond);
  EXPECT_EQ(h.poses[3].stamp_ns, kT0 + 3 * kNsPerSecond - 5);
  EXPECT_DOUBLE_EQ(h.poses[3].x_m, 3.0);
  EXPECT_DOUBLE_EQ(h.poses[3].yaw_rad, 0.25);
  EXPECT_EQ(h.poses[3].state, VehicleState::kTracking);
  ASSERT_EQ(h.events.size(), 2u);
  EXPECT_EQ(h.events[1].kind, FleetEventKind::kOffline);
  ASSERT_EQ(h.alerts.size(), 1u);  // still active: overlaps every range after its raise
  EXPECT_EQ(h.alerts[0].alert_id, "OFFLINE/IGV02");
  EXPECT_FALSE(h.truncated);
  EXPECT_TRUE(store->history({"IGV09", kT0, kT0 + kNsPerSecond, 100}).poses.empty());
}

TEST_F(SqliteStoreTest, AClearWithoutItsRaiseStandsAlone) {
  auto store = openSqliteStore(path_);
  FleetRecord r;
  r.alerts = {cleared(activeAlert(AlertKind::kOutOfMap, "IGV08", kT0, "out"), kT0 + 5, "back")};
  store->append(r);
  const auto state = store->load(100);
  EXPECT_TRUE(state.alerts.active.empty());
  ASSERT_EQ(state.alerts.cleared.size(), 1u);
  EXPECT_EQ(state.alerts.cleared[0].message, "back");
}

TEST_F(SqliteStoreTest, HistoryIsCutAtTheLimitOldestFirst) {
  auto store = openSqliteStore(path_);
  store->append(track("IGV01", 0, 50));
  const auto h = store->history({"IGV01", 0, kT0 + 100 * kNsPerSecond, 10});
  ASSERT_EQ(h.poses.size(), 10u);
  EXPECT_TRUE(h.truncated);
  EXPECT_EQ(h.poses.front().at_ns, kT0);
}

TEST_F(SqliteStoreTest, RetentionDeletesExactlyTheRowsOlderThanItsPeriod) {
  auto store = openSqliteStore(path_);
  const StampNs day = 86400 * kNsPerSecond;
  const StampNs now = kT0 + 10 * day;
  FleetRecord r;
  for (int d = 0; d <= 10; ++d) {
    const StampNs at = kT0 + d * day;
    r.poses.push_back(pose("IGV01", at, d));
    r.events.push_back({at, "IGV01", FleetEventKind::kStateChanged, "TRACKING -> DEGRADED"});
    const auto a = activeAlert(AlertKind::kDrift, "IGV01", at - 60 * kNsPerSecond, "drift");
    r.alerts.push_back(cleared(a, at, "cleared"));
  }
  // Raised 10 days ago and still active: never deleted.
  r.alerts.push_back(activeAlert(AlertKind::kSensorFault, "IGV01", kT0, "IMU at 40 Hz"));
  store->append(r);
  // 7 days: day 3 (exactly 7 days old) stays, days 0-2 go.
  const auto result = store->applyRetention(now, RetentionParams{7.0, 0});
  EXPECT_EQ(result.poses, 3u);
  EXPECT_EQ(result.events, 3u);
  EXPECT_EQ(result.alerts, 3u);
  const auto h = store->history({"IGV01", 0, now, 1000});
  ASSERT_EQ(h.poses.size(), 8u);
  EXPECT_EQ(h.poses.front().at_ns, kT0 + 3 * day);
  ASSERT_EQ(h.events.size(), 8u);
  EXPECT_EQ(h.events.front().at_ns, kT0 + 3 * day);
  const auto state = store->load(100);
  EXPECT_EQ(state.alerts.cleared.size(), 8u);
  ASSERT_EQ(state.alerts.active.size(), 1u);
  EXPECT_EQ(state.alerts.active[0].alert_id, "SENSOR_FAULT/IGV01");
  EXPECT_EQ(store->applyRetention(now, RetentionParams{7.0, 0}).poses, 0u);
}

TEST_F(SqliteStoreTest, TheSizeGuardDeletesTheOldestPosesFirst) {
  auto store = openSqliteStore(path_);
  FleetRecord r = track("IGV01", 0, 20000);
  r.alerts = {cleared(activeAlert(AlertKind::kDrift, "IGV01", kT0, "drift"), kT0 + 1, "cleared")};
  r.events = {{kT0, "IGV01", FleetEventKind::kSeen, "first report"}};
  store->append(r);
  const auto before = store->load(10).counts;
  ASSERT_GT(before.bytes, 1'000'000u);
  const std::uint64_t max = before.bytes / 2;
  const auto result = store->applyRetention(kT0 + 20000 * kNsPerSecond, {365.0, max});
  EXPECT_LE(result.bytes_after, max);
  EXPECT_GT(result.poses, 5000u);
  EXPECT_EQ(result.events, 0u);
  EXPECT_EQ(result.alerts, 0u);
  const auto h = store->history({"IGV01", 0, kT0 + 20000 * kNsPerSecond, 100000});
  ASSERT_FALSE(h.poses.empty());
  EXPECT_EQ(h.poses.back().at_ns, kT0 + 19999 * kNsPerSecond);  // the newest kept
  EXPECT_EQ(h.poses.size(), 20000u - result.poses);
  EXPECT_EQ(h.poses.front().at_ns, kT0 + static_cast<StampNs>(result.poses) * kNsPerSecond);
  EXPECT_EQ(h.events.size(), 1u);
  EXPECT_EQ(store->load(10).alerts.cleared.size(), 1u);
  EXPECT_LT(fs::file_size(path_), before.bytes);  // freed pages handed back
}

void expectOpenFails(const std::string& path, const std::string& why) {
  try {
    openSqliteStore(path);
    ADD_FAILURE() << "opened " << path;
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(why), std::string::npos) << message;
  }
}

TEST_F(SqliteStoreTest, AFileThatIsNoDatabaseIsAClearError) {
  std::ofstream(path_) << std::string(8192, 'x');
  expectOpenFails(path_, "not a database");
}

TEST_F(SqliteStoreTest, ADamagedDatabaseIsAClearError) {
  {
    auto store = openSqliteStore(path_);
    store->append(track("IGV01", 0, 5000));
    store->applyRetention(kT0, {365.0, 0});  // folds the WAL into the file
  }
  fs::remove(path_ + "-wal");
  fs::remove(path_ + "-shm");
  // Overwrite the middle pages (the tables' b-trees) with garbage; the header stays intact.
  const auto size = fs::file_size(path_);
  std::fstream file(path_, std::ios::in | std::ios::out | std::ios::binary);
  file.seekp(static_cast<std::streamoff>(size / 3));
  const std::string garbage(static_cast<std::size_t>(size / 3), '\x5a');
  file.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  file.close();
  expectOpenFails(path_, "monitor database");
}

void runSql(const std::string& path, const char* sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  sqlite3_close(db);
}

TEST_F(SqliteStoreTest, AnotherSchemaVersionIsAClearError) {
  openSqliteStore(path_);
  runSql(path_, "PRAGMA user_version = 7");
  expectOpenFails(path_, "schema version 7");
}

TEST_F(SqliteStoreTest, AnotherProgramsDatabaseIsAClearError) {
  runSql(path_, "CREATE TABLE messages (id INTEGER, data BLOB)");
  expectOpenFails(path_, "another program");
}

TEST_F(SqliteStoreTest, ARowOfAnUnknownKindIsAClearError) {
  auto store = openSqliteStore(path_);
  FleetRecord r;
  r.events = {{kT0, "IGV01", FleetEventKind::kSeen, "first report"}};
  store->append(r);
  runSql(path_, "UPDATE fleet_events SET kind = 'TELEPORTED'");
  try {
    store->history({"IGV01", 0, kT0, 10});
    ADD_FAILURE() << "read an unknown kind";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown fleet event kind 'TELEPORTED'"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(path_), std::string::npos) << e.what();
  }
}

TEST_F(SqliteStoreTest, AnUnwritableFolderIsAClearError) {
  expectOpenFails((dir_.path() / "missing" / "monitor.db").string(), "cannot open");
}

}  // namespace
}  // namespace duloc::monitor
