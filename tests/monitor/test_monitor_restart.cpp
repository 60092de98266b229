// The monitor's store across processes: a real duloc-mapserver, duloc-monitor with --db and the
// scripted fleet on a DDS domain of this test's own. After a SIGKILL and a restart on the same
// file, /api/alerts lists every alert raised before the kill and /api/history serves the fleet
// events and pose track recorded; at start the retention deletes the rows older than its period;
// a file that is no database stops the monitor with an error naming it. Every process is ended
// and its shared-memory files removed.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "duloc/monitor/sqlite_monitor_store.hpp"
#include "monitor_processes.hpp"

namespace duloc::monitor {
namespace {

using std::chrono::milliseconds;

class MonitorRestart : public testing::MonitorProcessFixture {
 protected:
  /// In a folder the monitor creates.
  std::string db() const { return (dir() / "state" / "monitor.db").string(); }

  static nlohmann::json get(int port, const std::string& path, int status = 200) {
    httplib::Client http("127.0.0.1", port);
    const auto reply = http.Get(path);
    EXPECT_TRUE(reply) << path;
    if (!reply) return {};
    EXPECT_EQ(reply->status, status) << path << ": " << reply->body;
    return nlohmann::json::parse(reply->body);
  }
};

/// alert_id/raised_ms -> the alert, over the active and the recently cleared alerts.
std::map<std::string, nlohmann::json> alertsByRaise(const nlohmann::json& alerts) {
  std::map<std::string, nlohmann::json> out;
  for (const char* list : {"active", "recent_cleared"}) {
    for (const auto& a : alerts[list]) {
      out[a["alert_id"].get<std::string>() + "@" + std::to_string(a["raised_ms"].get<long>())] = a;
    }
  }
  return out;
}

std::set<std::string> eventKinds(const nlohmann::json& history) {
  std::set<std::string> kinds;
  for (const auto& e : history["events"]) kinds.insert(e["kind"].get<std::string>());
  return kinds;
}

TEST_F(MonitorRestart, EveryAlertRaisedBeforeAKillIsListedAfterTheRestartWithTheHistory) {
  const int port = startMapAndMonitor({"--db", db()});
  ASSERT_GT(port, 0) << monitor()->errors();
  auto& script = startScript(4, 8.0, {"stop:IGV02@3", "drift:IGV03:0.15@2", "imu:IGV04:40@2"});
  ASSERT_EQ(script.waitForExit(60.0), 0) << script.errors();
  // The fleet is gone: every vehicle goes OFFLINE; then past the flush bound (1 s + a tick).
  ASSERT_TRUE(waitForLog(*monitor(), "raised OFFLINE/IGV04", milliseconds(8000)))
      << monitor()->errors();
  std::this_thread::sleep_for(milliseconds(2500));
  const auto before = alertsByRaise(get(port, "/api/alerts"));
  for (const char* id : {"OFFLINE/IGV01", "OFFLINE/IGV02", "DRIFT/IGV03", "SENSOR_FAULT/IGV04"}) {
    EXPECT_TRUE(std::any_of(before.begin(), before.end(),
                            [id](const auto& a) { return a.second["alert_id"] == id; }))
        << id << " was not raised";
  }
  monitor()->signal(SIGKILL);
  EXPECT_EQ(monitor()->waitForExit(10.0), 128 + SIGKILL);

  auto& restarted = startMonitor({"--db", db()}, "monitor-restarted");
  const int port2 = waitForHttpPort(restarted);
  ASSERT_GT(port2, 0) << restarted.errors();
  EXPECT_NE(restarted.errors().find("restored " + std::to_string(before.size()) + " alerts"),
            std::string::npos)
      << restarted.errors();
  const auto after = alertsByRaise(get(port2, "/api/alerts"));
  for (const auto& [key, alert] : before) {
    const auto it = after.find(key);
    ASSERT_NE(it, after.end()) << key << " lost across the restart";
    EXPECT_EQ(it->second["active"], alert["active"]) << key;
    EXPECT_EQ(it->second["kind"], alert["kind"]) << key;
    EXPECT_EQ(it->second["restored"], alert["active"].get<bool>()) << key;
  }

  const auto igv02 = get(port2, "/api/history?vehicle=IGV02");
  const auto& track = igv02["track"];
  EXPECT_GE(track["t_ms"].size(), 2u) << igv02.dump();
  EXPECT_LE(track["t_ms"].size(), 5u) << "more than one sample a second over its 3 s";
  EXPECT_EQ(track["x_m"].size(), track["t_ms"].size());
  EXPECT_EQ(eventKinds(igv02), (std::set<std::string>{"SEEN", "OFFLINE"})) << igv02.dump();
  EXPECT_FALSE(igv02["alerts"].empty());
  const auto igv01 = get(port2, "/api/history?vehicle=IGV01");
  EXPECT_GE(igv01["track"]["t_ms"].size(), 6u) << igv01.dump();
  // Only the samples of a range: the first two seconds of IGV01's track.
  const long first_ms = igv01["track"]["t_ms"][0].get<long>();
  const auto early =
      get(port2, "/api/history?vehicle=IGV01&from=" + std::to_string(first_ms * 1'000'000) +
                     "&to=" + std::to_string((first_ms + 1500) * 1'000'000));
  EXPECT_EQ(early["track"]["t_ms"].size(), 2u) << early.dump();
  EXPECT_TRUE(get(port2, "/api/history?vehicle=IGV77")["track"]["t_ms"].empty());
  EXPECT_FALSE(get(port2, "/api/history?vehicle=IGV01&from=noon", 400)["error"].empty());

  restarted.signal(SIGTERM);
  EXPECT_EQ(restarted.waitForExit(10.0), 0) << restarted.errors();
}

TEST_F(MonitorRestart, RetentionAtStartDeletesTheRowsOlderThanItsPeriod) {
  std::filesystem::create_directories(dir() / "state");
  const StampNs now = wallClockNs();
  const StampNs day = 86400 * kNsPerSecond;
  {
    auto store = openSqliteStore(db());
    FleetRecord r;
    for (StampNs at : {now - 10 * day, now - 8 * day, now - day}) {
      r.poses.push_back({at, at, "IGV05", 1.0, 2.0, 0.0, 0.0, 0.0, VehicleState::kTracking});
      r.events.push_back({at, "IGV05", FleetEventKind::kSeen, "first report"});
      Alert a;
      a.alert_id = "DRIFT/IGV05";
      a.vehicle_id = "IGV05";
      a.raised_ns = at - kNsPerSecond;
      a.cleared_ns = at;
      a.message = "cleared";
      r.alerts.push_back(a);
    }
    store->append(r);
  }
  auto& monitor = startMonitor({"--db", db(), "--retention-days", "7"});
  const int port = waitForHttpPort(monitor);
  ASSERT_GT(port, 0) << monitor.errors();
  EXPECT_NE(monitor.errors().find("deleted 2 alerts, 2 fleet events and 2 pose samples"),
            std::string::npos)
      << monitor.errors();
  const auto history = get(port, "/api/history?vehicle=IGV05");
  ASSERT_EQ(history["track"]["t_ms"].size(), 1u) << history.dump();
  EXPECT_EQ(history["track"]["t_ms"][0], (now - day) / 1'000'000);
  EXPECT_EQ(history["events"].size(), 1u);
  EXPECT_EQ(history["alerts"].size(), 1u);
  EXPECT_EQ(get(port, "/api/alerts")["recent_cleared"].size(), 1u);
  monitor.signal(SIGTERM);
  EXPECT_EQ(monitor.waitForExit(10.0), 0) << monitor.errors();
}

TEST_F(MonitorRestart, AFileThatIsNoDatabaseStopsTheMonitorNamingIt) {
  const std::string path = (dir() / "notes.db").string();
  std::ofstream(path) << std::string(4096, '#');
  auto& monitor = startMonitor({"--db", path});
  EXPECT_EQ(monitor.waitForExit(20.0), 1);
  EXPECT_NE(monitor.errors().find(path), std::string::npos) << monitor.errors();
  EXPECT_NE(monitor.errors().find("not a database"), std::string::npos) << monitor.errors();
}

}  // namespace
}  // namespace duloc::monitor
