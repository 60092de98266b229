// bench_monitor: the fleet monitor under a full fleet, on real processes. A map server, a
// duloc-monitor and the scripted fleet (32 vehicles x 20 Hz VehiclePose + 1 Hz VehicleHealth);
// during the run some vehicles report a 0.9 m map-check offset (DRIFT on one report) and some
// stop (OFFLINE after 1 s). Reports, as JSON on stdout:
//   - the monitor's CPU over the publishing window (utime + stime of /proc/<pid>/stat, the
//     figures getrusage reports for it), as % of one core, and its peak RSS;
//   - DRIFT latency: from the write of the health sample to the FleetAlert's arrival at the fleet
//     process; OFFLINE latency: from the vehicle's last sample to the alert's arrival (1 s of
//     silence is the rule itself);
//   - the time of GET /api/fleet with the whole fleet in it.
//   bench_monitor [--vehicles 32] [--duration 40] [--domain N]
#include <httplib.h>
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "monitor_processes.hpp"

namespace {

namespace mt = duloc::monitor::testing;
using std::chrono::milliseconds;

/// utime + stime of a process [s].
double cpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string field;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14 || i == 15) ticks += std::stod(field);
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

nlohmann::json summary(std::vector<double> values) {
  if (values.empty()) return {{"n", 0}};
  std::sort(values.begin(), values.end());
  return {{"n", values.size()},
          {"median_ms", values[values.size() / 2]},
          {"max_ms", values.back()},
          {"min_ms", values.front()}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_monitor: monitor CPU and pose-to-alert latency at fleet scale"};
  int vehicles = 32;
  double duration_s = 40.0;
  int domain = -1;
  app.add_option("--vehicles", vehicles, "fleet size")->capture_default_str();
  app.add_option("--duration", duration_s, "[s] of publishing")->capture_default_str();
  app.add_option("--domain", domain, "DDS domain (default: from the pid)");
  CLI11_PARSE(app, argc, argv);
  try {
    mt::MonitorProcessSet set(domain);
    const int port = set.startMapAndMonitor({});
    auto& monitor = *set.monitor();
    if (port <= 0) {
      std::cerr << "bench_monitor: monitor not ready\n" << monitor.errors();
      return 1;
    }
    std::vector<std::string> events;
    for (int k = 0; k < 6; ++k) {  // spread over the run, distinct vehicles
      char drift[64], stop[64];
      std::snprintf(drift, sizeof(drift), "step:IGV%02d:0.9@%.1f", 1 + k, 5.0 + 5.0 * k + 0.37 * k);
      std::snprintf(stop, sizeof(stop), "stop:IGV%02d@%.1f", vehicles - k, 7.5 + 5.0 * k);
      events.push_back(drift);
      events.push_back(stop);
    }
    auto& script = set.startScript(vehicles, duration_s, events);
    if (!mt::MonitorProcessSet::waitForLog(script, "monitor matched", milliseconds(60000))) {
      std::cerr << "bench_monitor: the fleet never matched the monitor\n" << script.errors();
      return 1;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = cpuSeconds(monitor.pid());
    std::this_thread::sleep_for(std::chrono::duration<double>(duration_s * 0.9));
    const double cpu1 = cpuSeconds(monitor.pid());
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<double> http_ms;
    httplib::Client http("127.0.0.1", port);
    for (int i = 0; i < 20; ++i) {
      const auto start = std::chrono::steady_clock::now();
      const auto reply = http.Get("/api/fleet");
      if (reply && reply->status == 200) {
        http_ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
      }
    }
    if (script.waitForExit(120.0) != 0) {
      std::cerr << "bench_monitor: fleet script failed\n" << script.errors();
      return 1;
    }
    const auto rss = mt::mst::rssOf(monitor.pid());
    const auto report = nlohmann::json::parse(script.output());
    std::vector<double> drift_ms, offline_ms;
    int missed = 0;
    for (const auto& e : report["events"]) {
      if (!e["raised"].get<bool>()) {
        ++missed;
        continue;
      }
      (e["kind"] == "step" ? drift_ms : offline_ms).push_back(e["latency_ms"].get<double>());
    }
    monitor.signal(SIGTERM);
    monitor.waitForExit(10.0);
    const nlohmann::json out = {{"vehicles", vehicles},
                                {"duration_s", duration_s},
                                {"poses_written", report["poses_written"]},
                                {"healths_written", report["healths_written"]},
                                {"monitor_cpu_percent", 100.0 * (cpu1 - cpu0) / wall},
                                {"monitor_peak_rss_mb", static_cast<double>(rss.peak) / 1048576.0},
                                {"drift_latency", summary(drift_ms)},
                                {"offline_latency", summary(offline_ms)},
                                {"alerts_missed", missed},
                                {"http_fleet_get", summary(http_ms)}};
    std::cout << out.dump(1) << "\n";
    return missed == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_monitor: " << e.what() << "\n";
    return 1;
  }
}
