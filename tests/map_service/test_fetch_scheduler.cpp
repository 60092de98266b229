// The tile client's FetchScheduler stepped through time by hand: a map server restarted or gone
// mid-fetch, error replies, a re-tiled map and the fallback directory, with no threads, no
// sockets and no sleeping. A reply is "checked" here by building the held tile directly.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "duloc/map_tiles/tile_id.hpp"
#include "duloc/tile_client/fetch_scheduler.hpp"

namespace duloc::tile_client {
namespace {

const SchedulerTime kStart = SchedulerTime{} + std::chrono::hours(1);

SchedulerTime at(double s) { return kStart + secondsOf(s); }

std::string tileAt(int ix) { return map_tiles::tileName({ix, 0}); }

map_tiles::TileCatalog manifest(const std::string& server, std::uint64_t tile_version, int n = 4) {
  map_tiles::TileCatalog catalog;
  catalog.map_id = "port";
  catalog.manifest_version = tile_version;
  catalog.tile_size_m = 50.0;
  catalog.server_id = server;
  for (int ix = 0; ix < n; ++ix) {
    map_tiles::TileCatalogEntry entry;
    entry.name = tileAt(ix);
    entry.ix = ix;
    entry.min_x_m = ix * 50.0;
    entry.max_x_m = (ix + 1) * 50.0;
    entry.max_y_m = 50.0;
    entry.version = tile_version;
    entry.sha256 = entry.name + "-v" + std::to_string(tile_version);
    entry.size_bytes = 1000;
    catalog.tiles.push_back(entry);
  }
  map_tiles::sortEntries(catalog);
  return catalog;
}

TileClientConfig fastRetries() {
  TileClientConfig config;
  config.client_id = "IGV07";
  config.max_in_flight = 2;
  config.retry.attempt_timeout_s = 1.0;  // attempts take 1, 2, 4 s
  config.retry.backoff_initial_s = 0.1;
  config.retry.backoff_max_s = 0.4;
  config.retry.jitter = 0.0;
  config.retry.max_attempts = 3;
  config.retry.failed_rest_s = 2.0;
  config.manifest_timeout_s = 1.0;
  return config;
}

std::vector<std::string> allTiles(int n = 4) {
  std::vector<std::string> names;
  for (int ix = 0; ix < n; ++ix) names.push_back(tileAt(ix));
  return names;
}

TileResponse okReply(const TileRequest& request) {
  TileResponse response;
  response.request_id = request.request_id;
  response.map_id = request.map_id;
  response.name = request.name;
  response.version = request.version;
  response.source = "dds";
  return response;
}

TileResponse errorReply(const TileRequest& request, ReplyStatus status) {
  TileResponse response = okReply(request);
  response.status = status;
  return response;
}

/// What a passing hash and decode check yields for a reply to `check`.
VerifyResult intact(const TileCheck& check) {
  auto tile = std::make_shared<HeldTile>();
  tile->name = check.response.name;
  tile->version = check.listed ? check.listed->version : check.response.version;
  tile->sha256 = check.listed ? check.listed->sha256 : check.response.sha256;
  tile->file_bytes = 1000;
  tile->source = check.response.source;
  return {tile, VerifyFailure::kNone, ""};
}

/// Delivers an OK reply and passes its check; false when the scheduler did not take it.
bool deliver(FetchScheduler& scheduler, const TileRequest& request, SchedulerTime now) {
  auto check = scheduler.onReply(okReply(request), now);
  if (!check) return false;
  scheduler.checked(request.name, intact(*check), now, now);
  return true;
}

/// Ticks every 0.1 s from `from` to `to`, collecting what the scheduler asks for.
FetchWork runUntil(FetchScheduler& scheduler, double from, double to, bool ready) {
  FetchWork all;
  for (double t = from; t <= to + 1e-9; t += 0.1) {
    FetchWork work = scheduler.tick(at(t), ready);
    all.read_fallback_catalog |= work.read_fallback_catalog;
    for (auto& r : work.requests) all.requests.push_back(std::move(r));
    for (auto& f : work.fallback) all.fallback.push_back(std::move(f));
    for (std::size_t i = 0; i < work.requests.size(); ++i) scheduler.sent(true);
  }
  return all;
}

std::set<std::string> namesOf(const std::vector<TileRequest>& requests) {
  std::set<std::string> names;
  for (const auto& r : requests) names.insert(r.name);
  return names;
}

TEST(FetchScheduler, ARestartedServerIsAskedAgainAtOnceAndEveryTileArrives) {
  FetchScheduler scheduler(fastRetries(), false, 1, kStart, "dds:test");
  scheduler.want(allTiles());
  ASSERT_TRUE(scheduler.onCatalog(manifest("server-A", 1), at(0)));
  FetchWork first = scheduler.tick(at(0), true);
  ASSERT_EQ(first.requests.size(), 2u);  // max_in_flight
  ASSERT_TRUE(deliver(scheduler, first.requests[0], at(0.2)));
  FetchWork second = scheduler.tick(at(0.2), true);
  ASSERT_EQ(second.requests.size(), 1u);  // a slot came free
  // The server dies with two requests open; its replacement publishes its manifest at 0.8 s.
  EXPECT_TRUE(runUntil(scheduler, 0.3, 0.7, false).requests.empty());
  ASSERT_TRUE(scheduler.onCatalog(manifest("server-B", 1), at(0.8)));
  FetchWork again = scheduler.tick(at(0.8), true);
  EXPECT_EQ(namesOf(again.requests),
            (std::set<std::string>{first.requests[1].name, second.requests[0].name}));
  EXPECT_EQ(scheduler.stats().timeouts, 0u);  // asked again without waiting out the attempts
  // A late reply of the dead server to the first request is as good as the new one (the hash
  // check decides); the new server's answer to the same tile is then stale.
  EXPECT_TRUE(deliver(scheduler, first.requests[1], at(0.9)));
  EXPECT_FALSE(deliver(
      scheduler,
      again.requests[0].name == first.requests[1].name ? again.requests[0] : again.requests[1],
      at(0.9)));
  EXPECT_EQ(scheduler.stats().stale_replies, 1u);
  for (const auto& request : runUntil(scheduler, 1.0, 1.0, true).requests) {
    deliver(scheduler, request, at(1.0));
  }
  for (const auto& request : again.requests) deliver(scheduler, request, at(1.1));
  EXPECT_TRUE(scheduler.allLoaded()) << scheduler.missingTiles().size() << " missing";
  EXPECT_EQ(scheduler.fetchesInProgress(), 0u);
  EXPECT_EQ(scheduler.stats().tiles_loaded, 4u);
}

TEST(FetchScheduler, ASilentServerUsesUpTheAttemptsOfEveryFetchThenTheFallbackReadsThem) {
  TileClientConfig config = fastRetries();
  config.max_in_flight = 4;  // every fetch times out in the same ticks
  FetchScheduler scheduler(config, true, 1, kStart, "dds:test");
  scheduler.want(allTiles());
  ASSERT_TRUE(scheduler.onCatalog(manifest("server-A", 1), at(0)));
  // Matched but never answering (killed mid-reply before discovery notices): 1 + 2 + 4 s of
  // attempts and two backoffs, then every tile goes to the fallback directory, once each.
  const FetchWork work = runUntil(scheduler, 0.0, 12.0, true);
  EXPECT_EQ(work.requests.size(), 12u);  // 4 tiles x 3 attempts
  std::multiset<std::string> fallback;
  for (const auto& check : work.fallback) fallback.insert(check.response.name);
  const std::vector<std::string> names = allTiles();
  EXPECT_EQ(fallback, std::multiset<std::string>(names.begin(), names.end()));
  const TileClientStats stats = scheduler.stats();
  EXPECT_EQ(stats.failed_fetches, 4u);
  EXPECT_EQ(stats.timeouts, 12u);
  EXPECT_EQ(stats.retries, 8u);
  EXPECT_EQ(scheduler.fetchesInProgress(), 0u);
  for (const auto& check : work.fallback) {
    ASSERT_TRUE(check.listed.has_value());
    TileCheck read = check;
    read.response.source = "dir:tiles";
    scheduler.fallbackRead(check.response.name, intact(read), at(12.1));
  }
  EXPECT_TRUE(scheduler.allLoaded());
  EXPECT_EQ(scheduler.stats().fallback_loads, 4u);
}

TEST(FetchScheduler, WithoutAFallbackAFailedTileRestsThenIsAskedForAgain) {
  FetchScheduler scheduler(fastRetries(), false, 1, kStart, "dds:test");
  scheduler.want({tileAt(0)});
  ASSERT_TRUE(scheduler.onCatalog(manifest("server-A", 1), at(0)));
  // Attempts at 0, 1.2 and 3.5 s end at about 7.6 s; then the tile rests for 2 s.
  EXPECT_EQ(runUntil(scheduler, 0.0, 8.0, true).requests.size(), 3u);
  EXPECT_EQ(scheduler.stats().failed_fetches, 1u);
  EXPECT_TRUE(runUntil(scheduler, 8.1, 9.4, true).requests.empty());
  const FetchWork later = runUntil(scheduler, 9.5, 10.5, true);
  ASSERT_EQ(later.requests.size(), 1u);
  EXPECT_TRUE(deliver(scheduler, later.requests[0], at(10.5)));
  EXPECT_TRUE(scheduler.allLoaded());
}

TEST(FetchScheduler, NoServerAtAllFallsBackToTheDirectoryManifestAndTiles) {
  FetchScheduler scheduler(fastRetries(), true, 1, kStart, "dds:test");
  scheduler.want({tileAt(0), tileAt(1)});
  EXPECT_FALSE(scheduler.tick(at(0.5), false).read_fallback_catalog);
  const FetchWork late = scheduler.tick(at(1.1), false);
  ASSERT_TRUE(late.read_fallback_catalog);
  scheduler.useFallbackCatalog(manifest("", 1));
  const FetchWork work = scheduler.tick(at(1.1), false);
  EXPECT_TRUE(work.requests.empty());
  ASSERT_EQ(work.fallback.size(), 2u);  // straight to the directory, no attempts wasted
  EXPECT_EQ(scheduler.stats().timeouts, 0u);
}

TEST(FetchScheduler, NotFoundRestsUnavailableBacksOffAndARejectedTileIsAskedForAtOnce) {
  TileClientConfig config = fastRetries();
  config.max_in_flight = 3;
  FetchScheduler scheduler(config, false, 1, kStart, "dds:test");
  scheduler.want({tileAt(0), tileAt(1), tileAt(2)});
  ASSERT_TRUE(scheduler.onCatalog(manifest("server-A", 1), at(0)));
  const FetchWork work = scheduler.tick(at(0), true);
  ASSERT_EQ(work.requests.size(), 3u);
  EXPECT_FALSE(scheduler.onReply(errorReply(work.requests[0], ReplyStatus::kNotFound), at(0.1)));
  EXPECT_FALSE(scheduler.onReply(errorReply(work.requests[1], ReplyStatus::kUnavailable), at(0.1)));
  auto check = scheduler.onReply(okReply(work.requests[2]), at(0.1));
  ASSERT_TRUE(check);
  scheduler.checked(work.requests[2].name, {nullptr, VerifyFailure::kHashMismatch, "flipped"},
                    at(0.1), at(0.1));
  EXPECT_EQ(namesOf(scheduler.tick(at(0.1), true).requests),
            std::set<std::string>{tileAt(2)});  // at once, no backoff
  EXPECT_EQ(namesOf(runUntil(scheduler, 0.2, 0.3, true).requests),
            std::set<std::string>{tileAt(1)});  // after the 0.1 s backoff
  EXPECT_TRUE(runUntil(scheduler, 0.4, 2.0, true).requests.empty());
  EXPECT_EQ(namesOf(runUntil(scheduler, 2.1, 2.2, true).requests),
            std::set<std::string>{tileAt(0)});  // its 2 s rest is over
  const TileClientStats stats = scheduler.stats();
  EXPECT_EQ(stats.not_found, 1u);
  EXPECT_EQ(stats.unavailable, 1u);
  EXPECT_EQ(stats.hash_mismatches, 1u);
  EXPECT_EQ(stats.failed_fetches, 0u);
}

TEST(FetchScheduler, ANewManifestMarksHeldTilesOutdatedAndFetchesTheNewVersion) {
  FetchScheduler scheduler(fastRetries(), false, 1, kStart, "dds:test");
  scheduler.want({tileAt(0)});
  ASSERT_TRUE(scheduler.onCatalog(manifest("server-A", 1), at(0)));
  ASSERT_TRUE(deliver(scheduler, scheduler.tick(at(0), true).requests.at(0), at(0.1)));
  ASSERT_TRUE(scheduler.allLoaded());
  ASSERT_TRUE(scheduler.onCatalog(manifest("server-A", 2), at(1.0)));
  ASSERT_EQ(scheduler.heldVersions().size(), 1u);
  EXPECT_TRUE(scheduler.heldVersions()[0].outdated);
  EXPECT_EQ(scheduler.missingTiles(), std::vector<std::string>{tileAt(0)});
  EXPECT_NE(scheduler.tile(tileAt(0)), nullptr);  // the old version serves until the new arrives
  const FetchWork work = scheduler.tick(at(1.0), true);
  ASSERT_EQ(work.requests.size(), 1u);
  EXPECT_EQ(work.requests[0].version, 2u);
  ASSERT_TRUE(deliver(scheduler, work.requests[0], at(1.1)));
  EXPECT_FALSE(scheduler.heldVersions()[0].outdated);
  EXPECT_EQ(scheduler.stats().outdated_seen, 1u);
}

TEST(FetchScheduler, RepliesForTilesNoLongerWantedOrOfAnotherMapAreDropped) {
  FetchScheduler scheduler(fastRetries(), false, 1, kStart, "dds:test");
  scheduler.want({tileAt(0)});
  ASSERT_TRUE(scheduler.onCatalog(manifest("server-A", 1), at(0)));
  const FetchWork work = scheduler.tick(at(0), true);
  ASSERT_EQ(work.requests.size(), 1u);
  scheduler.want({tileAt(1)});
  scheduler.tick(at(0.1), true);
  EXPECT_FALSE(deliver(scheduler, work.requests[0], at(0.2)));
  EXPECT_EQ(scheduler.stats().stale_replies, 1u);
  map_tiles::TileCatalog other = manifest("server-A", 1);
  other.map_id = "elsewhere";
  EXPECT_FALSE(scheduler.onCatalog(other, at(0.3)));
  EXPECT_EQ(scheduler.catalog()->map_id, "port");
}

}  // namespace
}  // namespace duloc::tile_client
