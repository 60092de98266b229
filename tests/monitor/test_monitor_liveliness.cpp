// OFFLINE with the vehicles' DDS liveliness, across processes: a real duloc-mapserver and
// duloc-monitor, and the scripted fleet (monitor_fleet_script), whose vehicles assert their
// writers' liveliness from a heartbeat thread as the agent does. A vehicle alive on DDS but
// silent for 3 s (a starved estimator) raises no OFFLINE, one silent past the alive hold does,
// with its own reason; a vehicle that stops publishing is OFFLINE within 2 s; a vehicle process
// stopped with SIGSTOP is OFFLINE within 2 s and back once it continues.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "monitor_processes.hpp"

namespace duloc::monitor {
namespace {

using std::chrono::milliseconds;

class MonitorLiveliness : public testing::MonitorProcessFixture {
 protected:
  static nlohmann::json get(int port, const std::string& path) {
    httplib::Client http("127.0.0.1", port);
    const auto reply = http.Get(path);
    if (!reply || reply->status != 200) return nlohmann::json::object();
    return nlohmann::json::parse(reply->body);
  }

  /// The vehicle's entry of /api/fleet (null when absent).
  static nlohmann::json vehicle(int port, const std::string& id) {
    const auto fleet = get(port, "/api/fleet");
    for (const auto& v : fleet.value("vehicles", nlohmann::json::array())) {
      if (v["vehicle_id"] == id) return v;
    }
    return nullptr;
  }

  /// Polls /api/alerts until `alert_id` is active (`active`) or in the recently cleared ones;
  /// the alert, or null after `timeout`.
  static nlohmann::json waitForAlert(int port, const std::string& alert_id, bool active,
                                     milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    do {
      const auto alerts = get(port, "/api/alerts");
      for (const auto& a : alerts.value(active ? "active" : "recent_cleared", nlohmann::json())) {
        if (a["alert_id"] == alert_id) return a;
      }
      std::this_thread::sleep_for(milliseconds(20));
    } while (std::chrono::steady_clock::now() < deadline);
    return nullptr;
  }

  static const nlohmann::json* event(const nlohmann::json& report, const std::string& vehicle) {
    for (const auto& e : report["events"]) {
      if (e["vehicle"] == vehicle) return &e;
    }
    return nullptr;
  }

  static std::string messageOf(const nlohmann::json& report, const std::string& alert_id) {
    for (const auto& a : report["alerts"]) {
      if (a["alert_id"] == alert_id && a["active"].get<bool>()) return a["message"];
    }
    return "";
  }

  static std::int64_t wallMs() {
    return std::chrono::duration_cast<milliseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
  }
};

TEST_F(MonitorLiveliness, AVehicleAliveOnDdsButSilentIsOfflineOnlyAfterTheAliveHold) {
  ASSERT_GT(startMapAndMonitor({}), 0) << monitor()->errors();
  auto& monitor = *this->monitor();
  // IGV02 silent 3 s and IGV03 7 s, both with their heartbeat running; IGV04 gone (no samples,
  // no heartbeat); IGV01 drives on throughout.
  auto& script = startScript(4, 14.0, {"mute:IGV02:3@4", "mute:IGV03:7@4", "stop:IGV04@4"});
  ASSERT_EQ(script.waitForExit(90.0), 0) << script.errors();
  const auto report = nlohmann::json::parse(script.output());
  EXPECT_EQ(report["write_failures"], 0);

  const auto* short_mute = event(report, "IGV02");
  ASSERT_NE(short_mute, nullptr);
  EXPECT_FALSE((*short_mute)["raised"].get<bool>()) << short_mute->dump() << monitor.errors();

  const auto* long_mute = event(report, "IGV03");
  ASSERT_NE(long_mute, nullptr);
  ASSERT_TRUE((*long_mute)["raised"].get<bool>()) << long_mute->dump() << monitor.errors();
  EXPECT_GE((*long_mute)["latency_ms"].get<double>(), 5000.0) << long_mute->dump();
  EXPECT_LE((*long_mute)["latency_ms"].get<double>(), 6500.0) << long_mute->dump();
  EXPECT_NE(messageOf(report, "OFFLINE/IGV03").find("while its DDS writer is alive"),
            std::string::npos)
      << report["alerts"].dump(1);

  const auto* gone = event(report, "IGV04");
  ASSERT_NE(gone, nullptr);
  ASSERT_TRUE((*gone)["raised"].get<bool>()) << gone->dump() << monitor.errors();
  EXPECT_GE((*gone)["latency_ms"].get<double>(), 1000.0) << gone->dump();
  EXPECT_LE((*gone)["latency_ms"].get<double>(), 2000.0) << gone->dump();
  EXPECT_NE(messageOf(report, "OFFLINE/IGV04").find("DDS liveliness lost"), std::string::npos)
      << report["alerts"].dump(1);

  for (const auto& a : report["alerts"]) {
    EXPECT_NE(a["alert_id"], "OFFLINE/IGV01") << a.dump();
    EXPECT_NE(a["alert_id"], "OFFLINE/IGV02") << a.dump();
  }
}

TEST_F(MonitorLiveliness, AVehicleProcessStoppedIsOfflineWithinTwoSecondsAndBackWhenItContinues) {
  const int port = startMapAndMonitor({});
  ASSERT_GT(port, 0) << monitor()->errors();
  auto& monitor = *this->monitor();
  startScript(3, 40.0, {});                                         // IGV01..IGV03 drive on
  auto& lone = startScript(1, 40.0, {}, {"--first", "4"}, "lone");  // IGV04, a process of its own
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  nlohmann::json v4;
  while (std::chrono::steady_clock::now() < deadline) {
    v4 = vehicle(port, "IGV04");
    if (!v4.is_null() && v4["online"].get<bool>() && v4["liveliness"] == "alive") break;
    std::this_thread::sleep_for(milliseconds(50));
  }
  ASSERT_EQ(v4.value("liveliness", ""), "alive") << v4.dump() << monitor.errors();

  const std::int64_t stopped_ms = wallMs();
  lone.signal(SIGSTOP);  // every thread of it, its heartbeat too
  const auto offline = waitForAlert(port, "OFFLINE/IGV04", true, milliseconds(10000));
  lone.signal(SIGCONT);
  ASSERT_FALSE(offline.is_null()) << monitor.errors();
  EXPECT_LE(offline["raised_ms"].get<std::int64_t>() - stopped_ms, 2000) << offline.dump();
  EXPECT_NE(offline["message"].get<std::string>().find("DDS liveliness lost"), std::string::npos)
      << offline.dump();
  EXPECT_TRUE(waitForAlert(port, "OFFLINE/IGV01", true, milliseconds(0)).is_null());

  // It continues: online again at its first sample, alive again.
  EXPECT_FALSE(waitForAlert(port, "OFFLINE/IGV04", false, milliseconds(5000)).is_null())
      << monitor.errors();
  EXPECT_EQ(vehicle(port, "IGV04").value("liveliness", ""), "alive");
}

}  // namespace
}  // namespace duloc::monitor
