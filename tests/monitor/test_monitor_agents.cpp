// The monitor with real agents: duloc-mapserver on the yard fixture's tiles (survey -> map ->
// 50 m tiles, as tests/wire makes it), two duloc-agent processes replaying the fixture's
// drive with their tiles from the server, and duloc-monitor. The monitor sees both vehicles
// inside the coverage with their health; a healthy vehicle raises nothing; a vehicle that falls
// silent mid-run (--fault silent-after) is OFFLINE within 2 s of its last report, its DDS
// liveliness lost with it; an agent killed with SIGKILL is OFFLINE within 2 s. (Whether a
// real agent's fault makes it drift is the estimator's business and varies with it; DRIFT over
// DDS is tested with the scripted fleet, and scored against ground truth by duloc-fleet.)
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <thread>

#include "monitor_processes.hpp"

namespace duloc::monitor {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

const fs::path kFixture = DULOC_MONITOR_YARD_FIXTURE;

class MonitorWithAgents : public testing::MonitorProcessFixture {
 protected:
  static void SetUpTestSuite() {
    // Under flock: ctest may start this suite's tests in parallel, and the first makes it.
    const std::string command = "flock " + kFixture.string() + ".lock " +
                                DULOC_MONITOR_YARD_FIXTURE_SCRIPT + " " + DULOC_MONITOR_BIN_DIR +
                                " " + kFixture.string();
    ASSERT_EQ(std::system(command.c_str()), 0) << "fixture: " << command;
  }

  process::ChildProcess& startAgent(const std::string& vehicle, std::vector<std::string> extra) {
    std::vector<std::string> argv{std::string(DULOC_MONITOR_BIN_DIR) + "/duloc-agent",
                                  "live",
                                  "--vehicle",
                                  vehicle,
                                  "--source",
                                  "bag:" + (kFixture / "d" / vehicle).string(),
                                  "--map-server",
                                  "dds",
                                  "--rate",
                                  "1"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return spawn(vehicle, argv);
  }

  static nlohmann::json get(int port, const std::string& path) {
    httplib::Client http("127.0.0.1", port);
    const auto reply = http.Get(path);
    if (!reply || reply->status != 200) return nlohmann::json::object();
    return nlohmann::json::parse(reply->body);
  }

  static const nlohmann::json* vehicle(const nlohmann::json& fleet, const std::string& id) {
    if (!fleet.contains("vehicles")) return nullptr;
    for (const auto& v : fleet["vehicles"]) {
      if (v["vehicle_id"] == id) return &v;
    }
    return nullptr;
  }

  /// Waits until every vehicle of `ids` is online with its health and, when `alive`, its DDS
  /// writers alive; false after 60 s.
  static bool waitOnline(int port, const std::vector<std::string>& ids, bool alive) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      const auto fleet = get(port, "/api/fleet");
      bool all = true;
      for (const auto& id : ids) {
        const auto* v = vehicle(fleet, id);
        all = all && v && (*v)["online"].get<bool>() && !(*v)["health"].is_null() &&
              (!alive || (*v)["liveliness"] == "alive");
      }
      if (all) return true;
      std::this_thread::sleep_for(milliseconds(200));
    }
    return false;
  }

  /// Every OFFLINE alert of `id` raised so far (active or cleared).
  static std::vector<nlohmann::json> offlineAlerts(int port, const std::string& id) {
    const auto alerts = get(port, "/api/alerts");
    std::vector<nlohmann::json> found;
    for (const char* list : {"active", "recent_cleared"}) {
      for (const auto& a : alerts.value(list, nlohmann::json::array())) {
        if (a["alert_id"] == "OFFLINE/" + id) found.push_back(a);
      }
    }
    return found;
  }
};

TEST_F(MonitorWithAgents, SeesEveryVehicleAndFlagsTheOneThatFallsSilent) {
  const int port = startMapAndMonitor({}, kFixture / "tiles");
  auto& monitor = *this->monitor();
  ASSERT_GT(port, 0) << monitor.errors();
  auto& healthy = startAgent("IGV01", {});
  auto& silent = startAgent("IGV02", {"--fault", "silent-after:10"});

  // Both vehicles online with their health.
  ASSERT_TRUE(waitOnline(port, {"IGV01", "IGV02"}, false))
      << get(port, "/api/fleet").dump(1) << get(port, "/api/alerts").dump(1) << monitor.errors()
      << healthy.errors() << silent.errors();

  ASSERT_TRUE(waitForLog(monitor, "raised OFFLINE/IGV02", milliseconds(40000)))
      << monitor.errors() << silent.errors();
  const auto fleet = get(port, "/api/fleet");
  const auto alerts = get(port, "/api/alerts");
  const auto* v2 = vehicle(fleet, "IGV02");
  ASSERT_NE(v2, nullptr);
  const nlohmann::json* offline = nullptr;
  for (const auto& a : alerts["active"]) {
    if (a["alert_id"] == "OFFLINE/IGV02") offline = &a;
  }
  ASSERT_NE(offline, nullptr) << alerts.dump(1);
  const auto silence_ms =
      (*offline)["raised_ms"].get<std::int64_t>() - (*v2)["last_report_ms"].get<std::int64_t>();
  EXPECT_GE(silence_ms, 1000);
  EXPECT_LE(silence_ms, 2000);
  // Its radio is dead: its heartbeat stopped with its samples, so its liveliness lapsed.
  EXPECT_NE((*offline)["message"].get<std::string>().find("DDS liveliness lost"), std::string::npos)
      << offline->dump();
  EXPECT_TRUE(silent.running()) << "the silent agent keeps running";

  // The healthy vehicle drove its whole run without a DRIFT, SENSOR_FAULT, OUT_OF_MAP or
  // MAP_STALE alert. (OFFLINE is left out: its run ends before the check, and then it is true.)
  ASSERT_EQ(healthy.waitForExit(60.0), 0) << healthy.errors();
  for (const auto* list : {&alerts["active"], &alerts["recent_cleared"]}) {
    for (const auto& a : *list) {
      if (a["kind"] == "OFFLINE") continue;
      EXPECT_NE(a["vehicle_id"], "IGV01") << a.dump();
    }
  }
  EXPECT_EQ(fleet["counters"]["malformed"], 0);
  EXPECT_EQ(fleet["counters"]["duplicate_samples"], 0);
}

TEST_F(MonitorWithAgents, AnAgentKilledWithSigkillIsOfflineWithinTwoSecondsTheOtherNever) {
  const int port = startMapAndMonitor({}, kFixture / "tiles");
  auto& monitor = *this->monitor();
  ASSERT_GT(port, 0) << monitor.errors();
  auto& healthy = startAgent("IGV01", {});
  auto& victim = startAgent("IGV02", {});
  ASSERT_TRUE(waitOnline(port, {"IGV01", "IGV02"}, true))
      << get(port, "/api/fleet").dump(1) << monitor.errors() << victim.errors();

  noteShmFiles(victim);
  const auto killed_ms =
      std::chrono::duration_cast<milliseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count();
  victim.signal(SIGKILL);
  ASSERT_TRUE(waitForLog(monitor, "raised OFFLINE/IGV02", milliseconds(10000))) << monitor.errors();
  const auto raised = offlineAlerts(port, "IGV02");
  ASSERT_FALSE(raised.empty()) << get(port, "/api/alerts").dump(1);
  EXPECT_LE(raised.front()["raised_ms"].get<std::int64_t>() - killed_ms, 2000)
      << raised.front().dump();
  EXPECT_NE(raised.front()["message"].get<std::string>().find("DDS liveliness lost"),
            std::string::npos)
      << raised.front().dump();
  // The other agent, alive and publishing throughout (its estimator busy on a loaded machine, at
  // most), was never OFFLINE while it ran.
  ASSERT_TRUE(healthy.running()) << healthy.errors();
  EXPECT_TRUE(offlineAlerts(port, "IGV01").empty()) << get(port, "/api/alerts").dump(1);
}

}  // namespace
}  // namespace duloc::monitor
