// duloc-tilefetch: a small tile client program. Fetches tiles through a TileClient from the map
// server (or a directory), re-checks every held tile's SHA-256 against the manifest, and prints a
// JSON report; used by the multi-process tests and the benchmark.
//   duloc-tilefetch --map-server dds --domain 7 --client-id IGV03 --tiles all
//   duloc-tilefetch --map-server dir:tiles/ --tiles t_+0000_+0000,t_+0001_+0000
// Exit code: 0 all tiles held and intact, 2 some missing or bad, 1 usage or setup error.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "duloc/common/logger.hpp"
#include "duloc/common/statistics.hpp"
#include "duloc/map_tiles/sha256.hpp"
#include "duloc/tile_client/dds_tile_transport.hpp"
#include "duloc/tile_client/dir_tile_transport.hpp"
#include "duloc/tile_client/tile_client.hpp"
#include "duloc/wire/dds_qos.hpp"
#include "duloc/wire/dds_security.hpp"
#include "duloc/wire/domain.hpp"

namespace {

using duloc::percentile;
using duloc::tile_client::TileClient;
using Ms = std::chrono::milliseconds;

struct Options {
  std::string map_server = "dds";
  duloc::wire::MapParticipantConfig participant;
  duloc::tile_client::TileClientConfig client;
  std::string tiles = "all";  ///< "all", "first:N", or a comma-separated list
  double timeout_s = 30.0;
  double pause_s = 0.0;            ///< after the first half: pause, then fetch the rest
  std::uint64_t wait_version = 0;  ///< then wait for this manifest version and reload
  std::string go_file;             ///< after the manifest, wait for this file before fetching
  std::string level = "warn";
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::vector<std::string> chooseTiles(const Options& options,
                                     const duloc::map_tiles::TileCatalog& catalog) {
  std::vector<std::string> all;
  for (const auto& entry : catalog.tiles) all.push_back(entry.name);
  if (options.tiles == "all") return all;
  if (options.tiles.rfind("first:", 0) == 0) {
    const auto n = static_cast<std::size_t>(std::stoul(options.tiles.substr(6)));
    all.resize(std::min(n, all.size()));
    return all;
  }
  return split(options.tiles);
}

/// Every wanted tile held, at the manifest's version, with bytes that hash to the manifest's
/// SHA-256.
nlohmann::json checkHeld(TileClient& client, const std::vector<std::string>& names, bool& all_ok) {
  const auto catalog = client.catalog();
  nlohmann::json tiles = nlohmann::json::array();
  all_ok = catalog.has_value();
  for (const auto& name : names) {
    const auto held = client.tile(name);
    const auto* entry = catalog ? catalog->find(name) : nullptr;
    bool ok = held && entry && held->version == entry->version && held->sha256 == entry->sha256;
    if (ok && held->file) {
      ok = duloc::map_tiles::toHex(
               duloc::map_tiles::sha256(held->file->data(), held->file->size())) == entry->sha256;
    }
    all_ok = all_ok && ok;
    tiles.push_back({{"name", name},
                     {"held", held != nullptr},
                     {"version", held ? held->version : 0},
                     {"points", held && held->tile ? held->tile->points.size() : 0},
                     {"source", held ? held->source : ""},
                     {"intact", ok}});
  }
  return tiles;
}

nlohmann::json statsJson(const duloc::tile_client::TileClientStats& s) {
  return {{"manifests", s.manifests},
          {"manifest_version", s.manifest_version},
          {"server_id", s.server_id},
          {"requests_sent", s.requests_sent},
          {"tiles_loaded", s.tiles_loaded},
          {"timeouts", s.timeouts},
          {"retries", s.retries},
          {"hash_mismatches", s.hash_mismatches},
          {"decode_failures", s.decode_failures},
          {"not_found", s.not_found},
          {"bad_request", s.bad_request},
          {"unavailable", s.unavailable},
          {"stale_replies", s.stale_replies},
          {"incomplete_replies", s.incomplete_replies},
          {"failed_fetches", s.failed_fetches},
          {"fallback_loads", s.fallback_loads},
          {"evictions", s.evictions},
          {"outdated_seen", s.outdated_seen},
          {"held_tiles", s.held_tiles},
          {"held_mb", static_cast<double>(s.held_bytes) / 1048576.0}};
}

int fetch(const Options& options, const duloc::Logger& logger) {
  std::unique_ptr<duloc::tile_client::TileTransport> transport;
  if (options.map_server.rfind("dir:", 0) == 0) {
    transport = std::make_unique<duloc::tile_client::DirTileTransport>(options.map_server.substr(4),
                                                                       0.2, logger);
  } else {
    transport = std::make_unique<duloc::tile_client::DdsTileTransport>(
        options.participant, options.client.client_id, logger);
  }
  const auto t0 = std::chrono::steady_clock::now();
  TileClient client(options.client, std::move(transport), logger);
  const Ms timeout(static_cast<long>(options.timeout_s * 1000.0));
  nlohmann::json report{{"client_id", options.client.client_id}};
  std::vector<std::string> servers;
  if (!client.waitForManifest(timeout)) {
    report["error"] = "no manifest within timeout";
    std::cout << report.dump() << std::endl;
    return 2;
  }
  report["manifest_ms"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  logger.info("manifest received");
  // A benchmark starts every client's fetch at once, after all of them have discovered the server.
  while (!options.go_file.empty() && !std::filesystem::exists(options.go_file)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const auto epochMs = [] {
    return std::chrono::duration<double, std::milli>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
  };
  report["fetch_start_epoch_ms"] = epochMs();
  const auto names = chooseTiles(options, *client.catalog());
  const std::size_t half = options.pause_s > 0.0 ? (names.size() + 1) / 2 : names.size();
  client.want({names.begin(), names.begin() + static_cast<long>(half)});
  bool loaded = client.waitUntilLoaded(timeout);
  servers.push_back(client.stats().server_id);
  // Tests wait for this line before they change the store or kill the server.
  logger.info("initial load: {} of {} tiles held", half - client.missingTiles().size(), half);
  if (options.pause_s > 0.0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(options.pause_s));
    client.want(names);
    loaded = client.waitUntilLoaded(timeout) && loaded;
    servers.push_back(client.stats().server_id);
  }
  report["first_load_ms"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  report["loaded_epoch_ms"] = epochMs();
  if (options.wait_version > 0) {
    const bool seen = client.waitForManifestVersion(options.wait_version, timeout);
    report["saw_version"] = seen;
    loaded = seen && client.waitUntilLoaded(timeout) && loaded;
  }
  bool intact = false;
  report["tiles"] = checkHeld(client, names, intact);
  const auto latencies = client.fetchLatenciesMs();
  report["elapsed_ms"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  report["latency_p50_ms"] = percentile(latencies, 0.5);
  report["latency_p99_ms"] = percentile(latencies, 0.99);
  report["latency_max_ms"] = percentile(latencies, 1.0);
  report["latencies_ms"] = latencies;
  const auto ready = client.readyLatenciesMs();
  report["ready_p50_ms"] = percentile(ready, 0.5);
  report["ready_p99_ms"] = percentile(ready, 0.99);
  report["server_ids"] = servers;
  report["stats"] = statsJson(client.stats());
  report["all_loaded"] = loaded;
  report["all_intact"] = intact;
  std::cout << report.dump() << std::endl;
  return loaded && intact ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"duloc-tilefetch: fetch map tiles and check them"};
  Options options;
  options.participant.profiles_file = duloc::wire::defaultProfilesFile();
  double budget_mb = 512.0;
  bool no_decode = false;
  app.add_option("--map-server", options.map_server, "dds, or dir:PATH for a local tile store")
      ->capture_default_str();
  app.add_option("--domain", options.participant.domain_id, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, duloc::wire::kMaxDomainId));
  app.add_option("--profiles", options.participant.profiles_file, "Fast DDS XML profiles")
      ->capture_default_str();
  app.add_option("--client-id", options.client.client_id, "vehicle id")->capture_default_str();
  duloc::wire::addSecurityOptions(app, options.participant.security, "");
  app.add_option("--map-id", options.client.map_id, "expected map id (empty: any)");
  app.add_option("--tiles", options.tiles, "all, first:N, or comma-separated tile names")
      ->capture_default_str();
  app.add_option("--timeout", options.timeout_s, "[s] per wait")->capture_default_str();
  app.add_option("--pause", options.pause_s, "[s] fetch half, pause, fetch the rest")
      ->capture_default_str();
  app.add_option("--wait-version", options.wait_version,
                 "then wait for this manifest version and reload");
  app.add_option("--go-file", options.go_file,
                 "after the manifest, wait for this file to exist before fetching");
  app.add_option("--max-in-flight", options.client.max_in_flight, "requests outstanding at once")
      ->capture_default_str();
  app.add_option("--attempt-timeout", options.client.retry.attempt_timeout_s,
                 "[s] per request attempt")
      ->capture_default_str();
  app.add_option("--budget-mb", budget_mb, "[MB] memory for held tiles")->capture_default_str();
  app.add_option("--fallback-dir", options.client.fallback_dir,
                 "local tile store used when the server fails");
  app.add_flag("--no-decode", no_decode, "only hash-check tiles, do not decode them");
  app.add_option("--log-level", options.level, "debug, info, warn, error")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  options.participant.name = options.client.client_id;
  options.client.memory_budget_bytes = static_cast<std::uint64_t>(budget_mb * 1048576.0);
  options.client.decode = !no_decode;
  options.client.keep_file_bytes = true;
  try {
    const duloc::Logger logger(duloc::makeStderrSink(), options.client.client_id,
                               duloc::parseLogLevel(options.level));
    return fetch(options, logger);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "duloc-tilefetch: %s\n", e.what());
    return 1;
  }
}
