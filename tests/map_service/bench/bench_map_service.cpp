// Benchmark of the map-tile service over loopback (not run in CI): a real duloc-mapserver and N
// duloc-tilefetch processes cold-starting at once, each fetching the same M tiles of ~1 MB.
// Reports per-tile fetch latency p50/p99 over all clients, total time, losses, the server's
// write statistics and RSS.
//   bench_map_service --clients 1 --tiles 20 --tile-mb 1
//   bench_map_service --clients 32 --tiles 20 --tile-mb 1
//   bench_map_service --store DIR --clients 1 --tiles all   (an existing store, e.g. the port map)
#include <signal.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "duloc/common/dds_shm_cleanup.hpp"
#include "duloc/common/statistics.hpp"
#include "duloc/wire/domain.hpp"
#include "map_service_support.hpp"

namespace mst = duloc::map_service::testing;
namespace process = duloc::process;
using duloc::percentile;
using Ms = std::chrono::milliseconds;

int main(int argc, char** argv) {
  CLI::App app{"bench_map_service: tile fetch latency and cold start over loopback"};
  int clients = 1;
  std::string tiles = "20";
  double tile_mb = 1.0;
  std::string store;
  std::string profiles;
  std::string keep_store;
  int max_in_flight = 2;
  int domain = -1;
  bool no_decode = false;
  bool no_preload = false;
  app.add_option("--domain", domain, "DDS domain id (default: derived from the pid)")
      ->check(CLI::Range(0, duloc::wire::kMaxDomainId));
  app.add_option("--clients", clients, "client processes started at once")->capture_default_str();
  app.add_option("--tiles", tiles, "tiles per client (a number, or all)")->capture_default_str();
  app.add_option("--tile-mb", tile_mb, "[MB] synthetic tile file size")->capture_default_str();
  app.add_option("--store", store, "use this tile store instead of a synthetic one");
  app.add_option("--write-store", keep_store, "only write the synthetic store here and exit");
  app.add_option("--profiles", profiles, "Fast DDS XML profiles for every process");
  app.add_option("--max-in-flight", max_in_flight, "requests outstanding per client")
      ->capture_default_str();
  app.add_flag("--no-decode", no_decode, "clients only hash-check tiles");
  app.add_flag("--no-preload", no_preload, "the server reads tiles only when asked");
  CLI11_PARSE(app, argc, argv);

  mst::TempDir work("bench_map_service");
  std::string tiles_dir = store;
  mst::SyntheticStoreParams params;
  const int count = tiles == "all" ? 0 : std::stoi(tiles);
  if (tiles_dir.empty() || !keep_store.empty()) {
    // Calibrate points per tile on a one-tile store: random points barely compress, but the
    // format's exact ratio is the tile library's business.
    params.tiles_x = 1;
    params.tiles_y = 1;
    params.points_per_tile = 10000;
    for (int pass = 0; pass < 2; ++pass) {  // the second pass corrects for the fixed overhead
      const auto probe =
          mst::writeSyntheticStore(work.path() / ("probe" + std::to_string(pass)), params);
      const double bytes_per_point = static_cast<double>(probe.tiles.front().size_bytes) /
                                     static_cast<double>(params.points_per_tile);
      params.points_per_tile = static_cast<std::size_t>(tile_mb * 1048576.0 / bytes_per_point);
    }
    params.tiles_x = std::max(1, count == 0 ? 20 : count);
    tiles_dir = keep_store.empty() ? (work.path() / "tiles").string() : keep_store;
    const auto manifest = mst::writeSyntheticStore(tiles_dir, params);
    std::fprintf(stderr, "synthetic store: %zu tiles of %.2f MB\n", manifest.tiles.size(),
                 static_cast<double>(manifest.tiles.front().size_bytes) / 1048576.0);
    if (!keep_store.empty()) return 0;
  }
  if (domain < 0) domain = mst::testDomain();
  const auto run_start = std::chrono::system_clock::now();
  mst::DomainProcesses processes(domain, work.path());  // appends "--domain N"
  std::vector<std::string> common;
  if (!profiles.empty()) common.insert(common.end(), {"--profiles", profiles});
  std::vector<std::string> server_argv{DULOC_MAPSERVER_BIN, "--tiles", tiles_dir,
                                       "--stats-interval", "0"};
  server_argv.insert(server_argv.end(), common.begin(), common.end());
  if (no_preload) server_argv.push_back("--no-preload");
  process::ChildProcess* server = &processes.spawn("server", server_argv);
  // Until the server is up (and has preloaded): the clients' cold start is what is measured.
  const auto up_deadline = std::chrono::steady_clock::now() + Ms(60000);
  while (server->errors().find("serving map") == std::string::npos &&
         std::chrono::steady_clock::now() < up_deadline) {
    std::this_thread::sleep_for(Ms(50));
  }
  const auto rss_idle = mst::rssOf(server->pid());

  std::vector<process::ChildProcess*> fetchers;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < clients; ++i) {
    char id[16];
    std::snprintf(id, sizeof id, "IGV%02d", i + 1);
    std::vector<std::string> a{DULOC_TILEFETCH_BIN,
                               "--client-id",
                               id,
                               "--log-level",
                               "info",
                               "--go-file",
                               (work.path() / "go").string(),
                               "--tiles",
                               count == 0 ? "all" : "first:" + std::to_string(count),
                               "--timeout",
                               "60",
                               "--max-in-flight",
                               std::to_string(max_in_flight)};
    if (no_decode) a.push_back("--no-decode");
    a.insert(a.end(), common.begin(), common.end());
    fetchers.push_back(&processes.spawn(id, a));
  }
  processes.noteShmFiles(*server);
  // Every client has discovered the server and holds the manifest: start their fetches at once.
  const auto ready_deadline = std::chrono::steady_clock::now() + Ms(120000);
  for (auto& f : fetchers) {
    while (f->running() && f->errors().find("manifest received") == std::string::npos &&
           std::chrono::steady_clock::now() < ready_deadline) {
      std::this_thread::sleep_for(Ms(20));
    }
  }
  const double discovery_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  { std::ofstream go(work.path() / "go"); }
  std::vector<double> latencies;
  double ready_p99 = 0.0;
  double fetch_start = 1e300;
  double fetch_end = 0.0;
  double slowest_ms = 0.0;
  int failed = 0;
  std::uint64_t loaded = 0;
  std::uint64_t retries = 0;
  std::uint64_t rejected = 0;
  for (auto& f : fetchers) {
    const int rc = f->waitForExit(120.0);
    failed += rc == 0 ? 0 : 1;
    if (rc != 0) {
      const std::string err = f->errors();
      std::fprintf(stderr, "client exit %d: %s\n", rc,
                   err.substr(err.size() > 1500 ? err.size() - 1500 : 0).c_str());
    }
    try {
      const auto report = nlohmann::json::parse(f->output());
      for (double l : report.at("latencies_ms")) latencies.push_back(l);
      slowest_ms = std::max(slowest_ms, report.at("first_load_ms").get<double>());
      ready_p99 = std::max(ready_p99, report.at("ready_p99_ms").get<double>());
      fetch_start = std::min(fetch_start, report.at("fetch_start_epoch_ms").get<double>());
      fetch_end = std::max(fetch_end, report.at("loaded_epoch_ms").get<double>());
      loaded += report.at("stats").at("tiles_loaded").get<std::uint64_t>();
      retries += report.at("stats").at("retries").get<std::uint64_t>();
      rejected += report.at("stats").at("hash_mismatches").get<std::uint64_t>();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "client report unreadable: %s\n%s\n", e.what(), f->errors().c_str());
    }
  }
  const double total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto rss = mst::rssOf(server->pid());
  server->signal(SIGINT);
  server->waitForExit(10.0);
  processes.stopAll();
  processes.removeShmFiles();
  // Also the files of clients that died without cleaning up: new since the start, mapped by none.
  process::removeStaleDdsFiles(domain, run_start);
  nlohmann::json out{{"clients", clients},
                     {"tiles_per_client", count},
                     {"tile_mb", tile_mb},
                     {"profiles", profiles.empty() ? "default" : profiles},
                     {"preload", !no_preload},
                     {"total_ms", total_ms},
                     {"slowest_client_ms", slowest_ms},
                     {"discovery_ms", discovery_ms},
                     {"fetch_phase_ms", fetch_end > 0.0 ? fetch_end - fetch_start : 0.0},
                     {"tiles_loaded", loaded},
                     {"clients_failed", failed},
                     {"retries", retries},
                     {"hash_mismatches", rejected},
                     {"latency_p50_ms", percentile(latencies, 0.5)},
                     {"latency_p99_ms", percentile(latencies, 0.99)},
                     {"latency_max_ms", percentile(latencies, 1.0)},
                     {"ready_p99_ms_worst_client", ready_p99},
                     {"server_rss_idle_mb", static_cast<double>(rss_idle.current) / 1048576.0},
                     {"server_rss_mb", static_cast<double>(rss.current) / 1048576.0},
                     {"server_rss_peak_mb", static_cast<double>(rss.peak) / 1048576.0}};
  std::cout << out.dump(2) << std::endl;
  std::cerr << server->errors().substr(
      server->errors().size() > 2000 ? server->errors().size() - 2000 : 0);
  return failed == 0 ? 0 : 2;
}
