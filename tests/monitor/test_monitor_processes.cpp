// Multi-process tests of the fleet monitor: a real duloc-mapserver (synthetic tile store: 4 x 2
// tiles of 50 m), a real duloc-monitor and the scripted fleet (monitor_fleet_script) on a DDS
// domain of this test's own. Each scripted fault must reach the FleetAlert topic (read by the
// script over DDS) and /api/alerts; a stopped vehicle is OFFLINE within 2 s and a drift past
// 0.5 m is flagged within 2 s. Every process is ended and its shared-memory files removed.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "map_service_support.hpp"
#include "monitor_processes.hpp"

namespace duloc::monitor {
namespace {

using std::chrono::milliseconds;

class MonitorProcesses : public testing::MonitorProcessFixture {};

std::set<std::string> activeIds(const nlohmann::json& alerts) {
  std::set<std::string> ids;
  for (const auto& a : alerts["active"]) ids.insert(a["alert_id"].get<std::string>());
  return ids;
}

TEST_F(MonitorProcesses, EveryScriptedFaultIsRaisedOverDdsAndOnTheDashboardFeed) {
  const int port = startMapAndMonitor({"--outdated-grace", "2"});
  auto& monitor = *this->monitor();
  ASSERT_GT(port, 0) << monitor.errors();

  auto& script = startScript(
      8, 14.0,
      {"stop:IGV02@3", "drift:IGV03:0.15@2", "evidence:IGV04,IGV05:t_+0001_+0000@2",
       "imu:IGV06:40@2", "outdated:IGV07:t_+0000_+0000@2", "leave:IGV08@2", "duplicate:IGV01@2"});
  ASSERT_EQ(script.waitForExit(90.0), 0) << script.errors();
  const auto report = nlohmann::json::parse(script.output());
  EXPECT_EQ(report["write_failures"], 0);
  // FleetStatus at 1 Hz, the last one with the whole fleet and its alerts.
  const auto& status = report["status"];
  EXPECT_GE(status["received"].get<int>(), 10) << status.dump();
  EXPECT_EQ(status["vehicles"], 8);
  EXPECT_EQ(status["vehicles_online"], 7);  // IGV02 stopped
  EXPECT_GE(status["active_alerts"].get<int>(), 6);
  EXPECT_EQ(status["stale_tiles"], nlohmann::json::array({"t_+0001_+0000"}));
  for (const auto& e : report["events"]) {
    if (e["kind"] == "duplicate") continue;
    EXPECT_TRUE(e["raised"].get<bool>()) << e.dump() << "\n" << monitor.errors();
    if (e["kind"] == "stop" || e["kind"] == "drift") {
      EXPECT_LE(e.value("latency_ms", 1e9), 2000.0) << e.dump();
    }
    if (e["kind"] == "stop") {
      EXPECT_GE(e.value("latency_ms", 0.0), 1000.0) << e.dump();
    }
  }

  httplib::Client http("127.0.0.1", port);
  const auto alerts = http.Get("/api/alerts");
  ASSERT_TRUE(alerts && alerts->status == 200);
  const auto active = activeIds(nlohmann::json::parse(alerts->body));
  for (const char* id : {"OFFLINE/IGV02", "DRIFT/IGV03", "MAP_STALE/t_+0001_+0000",
                         "SENSOR_FAULT/IGV06", "MAP_STALE/IGV07", "OUT_OF_MAP/IGV08"}) {
    EXPECT_EQ(active.count(id), 1u) << id << " not active in " << alerts->body;
  }
  EXPECT_EQ(active.count("DRIFT/IGV01"), 0u) << "the duplicate's poses were mixed in";
  EXPECT_EQ(active.count("DRIFT/IGV04"), 0u);

  const auto fleet_reply = http.Get("/api/fleet");
  ASSERT_TRUE(fleet_reply && fleet_reply->status == 200);
  const auto fleet = nlohmann::json::parse(fleet_reply->body);
  EXPECT_EQ(fleet["vehicle_count"], 8);
  EXPECT_GT(fleet["counters"]["duplicate_samples"].get<int>(), 100);
  EXPECT_EQ(fleet["counters"]["malformed"], 0);
  const auto tiles_reply = http.Get("/api/tiles");
  ASSERT_TRUE(tiles_reply && tiles_reply->status == 200);
  const auto tiles = nlohmann::json::parse(tiles_reply->body);
  ASSERT_EQ(tiles["tiles"].size(), 8u);
  int stale = 0;
  for (const auto& t : tiles["tiles"]) stale += t["stale"].get<bool>() ? 1 : 0;
  EXPECT_EQ(stale, 1);

  EXPECT_NE(monitor.errors().find("published by two writers"), std::string::npos);
  monitor.signal(SIGTERM);
  EXPECT_EQ(monitor.waitForExit(10.0), 0) << monitor.errors();
}

TEST_F(MonitorProcesses, AHealthyFleetRaisesNothingButOfflineWhenItLeaves) {
  // OFFLINE after 3 s here: a healthy fleet must raise nothing, and a loaded 2-core machine may
  // stall the script's publishing for over a second (that OFFLINE would be true).
  ASSERT_GT(startMapAndMonitor({"--offline-after", "3"}), 0) << monitor()->errors();
  auto& monitor = *this->monitor();
  auto& script = startScript(6, 8.0, {});
  ASSERT_EQ(script.waitForExit(60.0), 0) << script.errors();
  const auto report = nlohmann::json::parse(script.output());
  EXPECT_TRUE(report["alerts"].empty()) << report["alerts"].dump(1);
  EXPECT_GE(report["poses_written"].get<int>(), 6 * 8 * 20);
  // The fleet is gone: every vehicle goes OFFLINE.
  EXPECT_TRUE(waitForLog(monitor, "raised OFFLINE/IGV06", milliseconds(8000))) << monitor.errors();
}

}  // namespace
}  // namespace duloc::monitor
