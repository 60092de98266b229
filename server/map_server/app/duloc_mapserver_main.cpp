// duloc-mapserver: serves a tile store over DDS (manifest, tile requests, hot reload).
//   duloc-mapserver --tiles tiles/ [--domain N] [--profiles deploy/fastdds/duloc_profiles.xml]
// SIGINT / SIGTERM stop it cleanly (statistics logged on the way out).
#include <pthread.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <thread>

#include "duloc/common/logger.hpp"
#include "duloc/common/stop_signals.hpp"
#include "duloc/map_service/map_server.hpp"
#include "duloc/map_tiles/store_tile_source.hpp"
#include "duloc/wire/dds_qos.hpp"
#include "duloc/wire/dds_security.hpp"
#include "duloc/wire/domain.hpp"

int main(int argc, char** argv) {
  const sigset_t stop_signals = duloc::blockStopSignals();
  CLI::App app{"duloc-mapserver: the DuLoc Fleet map-tile service over DDS"};
  std::string tiles_dir;
  std::string level = "info";
  double cache_mb = 256.0;
  duloc::map_service::MapServerConfig config;
  config.participant.name = "duloc-mapserver";
  config.participant.profiles_file = duloc::wire::defaultProfilesFile();
  app.add_option("--tiles", tiles_dir, "tile store directory (manifest.json + tile files)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--domain", config.participant.domain_id, "DDS domain id")
      ->capture_default_str()
      ->check(CLI::Range(0, duloc::wire::kMaxDomainId));
  app.add_option("--profiles", config.participant.profiles_file,
                 "Fast DDS XML profiles (missing: built-in QoS)")
      ->capture_default_str();
  app.add_option("--name", config.participant.name, "participant name")->capture_default_str();
  duloc::wire::addSecurityOptions(app, config.participant.security, "mapserver");
  app.add_option("--poll-interval", config.poll_interval_s, "[s] store change check period")
      ->capture_default_str();
  app.add_option("--cache-mb", cache_mb, "[MB] verified tile files kept in memory")
      ->capture_default_str();
  bool no_preload = false;
  app.add_flag("--no-preload", no_preload, "do not read tiles into the cache before requests come");
  app.add_option("--stats-interval", config.stats_interval_s, "[s] statistics log period (0: off)")
      ->capture_default_str();
  app.add_option("--log-level", level, "debug, info, warn, error")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  config.cache_bytes = static_cast<std::uint64_t>(cache_mb * 1048576.0);
  config.preload = !no_preload;

  try {
    const duloc::Logger logger(duloc::makeStderrSink(), "duloc-mapserver",
                               duloc::parseLogLevel(level));
    auto source = std::make_unique<duloc::map_tiles::StoreTileSource>(tiles_dir, logger);
    duloc::map_service::MapServer server(config, std::move(source), logger);
    std::thread watcher([&server, &logger, stop_signals] {
      int signal_number = 0;
      sigwait(&stop_signals, &signal_number);
      if (signal_number != SIGUSR1) logger.info("signal {}: stopping", signal_number);
      server.stop();
    });
    server.run();
    pthread_kill(watcher.native_handle(), SIGUSR1);  // wakes the watcher if no signal came
    watcher.join();
    const auto stats = server.stats();
    return stats.write_failures == 0 ? 0 : 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "duloc-mapserver: %s\n", e.what());
    return 1;
  }
}
