// The map server and tile clients over real DDS within one process (each on its own
// participant, on a domain of this test's own): concurrent clients, NOT_FOUND and BAD_REQUEST
// replies, malformed requests, corrupt replies rejected and fetched again, the fallback
// directory, and timeouts without a server.
#include <duloc/wire/gen/map_service.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <mutex>
#include <thread>

#include "duloc/common/dds_shm_cleanup.hpp"
#include "duloc/map_service/map_server.hpp"
#include "duloc/map_tiles/sha256.hpp"
#include "duloc/map_tiles/store_tile_source.hpp"
#include "duloc/tile_client/dds_tile_transport.hpp"
#include "duloc/tile_client/tile_client.hpp"
#include "map_service_support.hpp"

namespace duloc::map_service {
namespace {

namespace mst = testing;
using std::chrono::milliseconds;

/// Runs a MapServer on its own thread for the lifetime of the object.
class ServerThread {
 public:
  ServerThread(MapServerConfig config, std::unique_ptr<map_tiles::TileSource> source)
      : server_(config, std::move(source)), thread_([this] { server_.run(); }) {}
  ~ServerThread() {
    server_.stop();
    thread_.join();
  }
  MapServer& server() { return server_; }

 private:
  MapServer server_;
  std::thread thread_;
};

/// Serves each tile corrupted (one flipped byte) on its first read, intact afterwards.
class CorruptOnceSource final : public map_tiles::TileSource {
 public:
  explicit CorruptOnceSource(const std::filesystem::path& dir) : inner_(dir) {}
  map_tiles::TileCatalog catalog() const override { return inner_.catalog(); }
  std::vector<std::uint8_t> readTile(const std::string& name,
                                     std::uint64_t version) const override {
    auto bytes = inner_.readTile(name, version);
    std::lock_guard<std::mutex> lock(mutex_);
    if (corrupted_.insert(name).second) bytes[bytes.size() / 3] ^= 0x10;
    return bytes;
  }
  bool refresh() override { return inner_.refresh(); }

 private:
  map_tiles::StoreTileSource inner_;
  mutable std::mutex mutex_;
  mutable std::set<std::string> corrupted_;
};

// Fast DDS listener bases have no virtual destructor; this one is final and held by value.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
/// Collects the replies routed to its participant.
class ReplyCollector final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    msg::TileReply reply;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&reply, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      std::lock_guard<std::mutex> lock(mutex);
      if (info.valid_data) replies.push_back(reply);
    }
  }
  std::mutex mutex;
  std::vector<msg::TileReply> replies;
};
#pragma GCC diagnostic pop

class MapServiceDds : public ::testing::Test {
 protected:
  void SetUp() override {
    // Server and clients share this process; deployed they never do. With Fast DDS 2.9's
    // intra-process delivery a client now and then never saw its routed replies (about 1 run
    // in 10), so these tests go through the shared-memory transport like separate processes.
    eprosima::fastrtps::LibrarySettingsAttributes settings;
    settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
    domain_ = mst::testDomain();
    params_.tiles_x = 4;
    params_.tiles_y = 2;
    manifest_ = mst::writeSyntheticStore(tiles(), params_);
  }
  void TearDown() override { process::removeDdsFiles({}, domain_); }

  std::filesystem::path tiles() const { return dir_.path() / "tiles"; }

  MapServerConfig serverConfig(std::uint64_t cache_bytes = 64u << 20) const {
    MapServerConfig c;
    c.participant.domain_id = domain_;
    c.participant.name = "test-mapserver";
    c.poll_interval_s = 0.1;
    c.cache_bytes = cache_bytes;
    c.stats_interval_s = 0.0;
    return c;
  }

  std::unique_ptr<tile_client::TileClient> client(const std::string& id,
                                                  tile_client::TileClientConfig config = {}) const {
    wire::MapParticipantConfig p;
    p.domain_id = domain_;
    p.name = id;
    config.client_id = id;
    config.keep_file_bytes = true;
    return std::make_unique<tile_client::TileClient>(
        config, std::make_unique<tile_client::DdsTileTransport>(p, id));
  }

  std::vector<std::string> allNames() const {
    std::vector<std::string> names;
    for (const auto& e : manifest_.tiles) names.push_back(e.name);
    return names;
  }

  void expectAllIntact(tile_client::TileClient& c) const {
    for (const auto& e : manifest_.tiles) {
      const auto held = c.tile(e.name);
      ASSERT_TRUE(held) << e.name;
      ASSERT_TRUE(held->file);
      EXPECT_EQ(map_tiles::toHex(map_tiles::sha256(held->file->data(), held->file->size())),
                e.sha256);
      EXPECT_EQ(held->version, e.version);
      ASSERT_TRUE(held->tile);
      EXPECT_EQ(held->tile->points.size(), params_.points_per_tile);
    }
  }

  template <typename Pred>
  static bool eventually(Pred pred, milliseconds timeout = milliseconds(10000)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!pred()) {
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(milliseconds(10));
    }
    return true;
  }

  mst::TempDir dir_{"map_service_dds"};
  int domain_ = 0;
  mst::SyntheticStoreParams params_;
  map_tiles::Manifest manifest_;
};

TEST_F(MapServiceDds, ConcurrentClientsGetEveryTileIntact) {
  ServerThread server(serverConfig(), std::make_unique<map_tiles::StoreTileSource>(tiles()));
  std::vector<std::unique_ptr<tile_client::TileClient>> clients;
  for (int i = 1; i <= 3; ++i) clients.push_back(client("IGV0" + std::to_string(i)));
  for (auto& c : clients) c->want(allNames());
  for (auto& c : clients) {
    ASSERT_TRUE(c->waitUntilLoaded(milliseconds(20000)))
        << c->missingTiles().size() << " missing; manifests " << c->stats().manifests << ", sent "
        << c->stats().requests_sent << ", timeouts " << c->stats().timeouts << ", stale "
        << c->stats().stale_replies << ", loaded " << c->stats().tiles_loaded
        << "; server requests " << server.server().stats().requests << ", unmatched "
        << server.server().stats().unmatched << ", ok " << server.server().stats().replies_ok;
    expectAllIntact(*c);
    EXPECT_EQ(c->stats().hash_mismatches, 0u);
    EXPECT_EQ(c->stats().manifest_version, manifest_.manifest_version);
    EXPECT_EQ(c->stats().server_id, server.server().serverId());
  }
  // The last reply can reach its client before the sender thread has counted it.
  EXPECT_TRUE(eventually(
      [&] { return server.server().stats().replies_ok >= 3u * manifest_.tiles.size(); }));
  const auto stats = server.server().stats();
  EXPECT_EQ(stats.write_failures, 0u);
  EXPECT_EQ(stats.malformed, 0u);
}

TEST_F(MapServiceDds, UnknownTileGetsNotFound) {
  ServerThread server(serverConfig(), std::make_unique<map_tiles::StoreTileSource>(tiles()));
  auto c = client("IGV07");
  const std::string unknown = "t_+0999_+0999";
  c->want({unknown, manifest_.tiles.front().name});
  ASSERT_TRUE(eventually([&] { return c->stats().not_found == 1 && c->stats().tiles_loaded == 1; }))
      << "not found " << c->stats().not_found << ", loaded " << c->stats().tiles_loaded << ", sent "
      << c->stats().requests_sent << ", timeouts " << c->stats().timeouts << ", stale "
      << c->stats().stale_replies << ", server not found " << server.server().stats().not_found
      << ", server ok " << server.server().stats().replies_ok;
  EXPECT_EQ(c->missingTiles(), std::vector<std::string>{unknown});
  EXPECT_EQ(c->tile(unknown), nullptr);
  EXPECT_GE(server.server().stats().not_found, 1u);
}

TEST_F(MapServiceDds, MalformedRequestsCountedDroppedAndWrongMapRejected) {
  ServerThread server(serverConfig(), std::make_unique<map_tiles::StoreTileSource>(tiles()));
  wire::MapParticipantConfig pc;
  pc.domain_id = domain_;
  pc.name = "raw-client";
  ReplyCollector collector;
  wire::MapParticipant raw(pc);
  auto* writer = raw.createWriter(wire::Endpoint::kRequestWriter);
  auto* reader = raw.createReader(wire::Endpoint::kReplyReader, &collector);
  // Like the tile client: ask only once this side has matched the server's reply writer, or a
  // reply written before that is lost to this volatile reader.
  ASSERT_TRUE(eventually([&] {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader->get_subscription_matched_status(status);
    return status.current_count > 0;
  }));
  const auto send = [&](std::uint64_t id, const std::string& client_id, const std::string& map_id) {
    msg::TileRequest r;
    r.request_id(id);
    r.client_id(client_id);
    r.map_id(map_id);
    r.tile_id(manifest_.tiles.front().name);
    ASSERT_TRUE(writer->write(&r));
  };
  send(0, "RAW", "synthetic");  // request id 0: malformed
  send(5, "", "synthetic");     // no client id: malformed
  send(6, "RAW", "harbour");    // well formed, another map: BAD_REQUEST
  send(7, "RAW", "synthetic");  // fine
  ASSERT_TRUE(eventually([&] {
    std::lock_guard<std::mutex> lock(collector.mutex);
    return collector.replies.size() >= 2;
  })) << "server: requests "
      << server.server().stats().requests << ", malformed " << server.server().stats().malformed
      << ", ok " << server.server().stats().replies_ok << ", bad "
      << server.server().stats().bad_request << ", unmatched " << server.server().stats().unmatched
      << "; replies " << collector.replies.size();
  EXPECT_TRUE(eventually([&] { return server.server().stats().malformed == 2; }));
  std::lock_guard<std::mutex> lock(collector.mutex);
  ASSERT_EQ(collector.replies.size(), 2u);
  for (const auto& reply : collector.replies) {
    EXPECT_EQ(reply.client_id(), "RAW");
    if (reply.request_id() == 6) {
      EXPECT_EQ(reply.status(), msg::TILE_BAD_REQUEST);
      EXPECT_NE(reply.message().find("harbour"), std::string::npos);
      EXPECT_TRUE(reply.data().empty());
    } else {
      EXPECT_EQ(reply.request_id(), 7u);
      EXPECT_EQ(reply.status(), msg::TILE_OK);
      EXPECT_EQ(map_tiles::toHex(map_tiles::sha256(reply.data().data(), reply.data().size())),
                manifest_.tiles.front().sha256);
    }
  }
  EXPECT_EQ(server.server().stats().bad_request, 1u);
}

TEST_F(MapServiceDds, CorruptReplyRejectedAndFetchedAgain) {
  // No server cache, so the second read of a tile comes from the source again, intact.
  ServerThread server(serverConfig(0), std::make_unique<CorruptOnceSource>(tiles()));
  auto c = client("IGV09");
  c->want(allNames());
  ASSERT_TRUE(c->waitUntilLoaded(milliseconds(20000))) << c->missingTiles().size() << " missing";
  expectAllIntact(*c);
  EXPECT_EQ(c->stats().hash_mismatches, manifest_.tiles.size());
  EXPECT_EQ(c->stats().tiles_loaded, manifest_.tiles.size());
}

TEST_F(MapServiceDds, FallbackDirectoryWithoutServer) {
  tile_client::TileClientConfig config;
  config.fallback_dir = tiles().string();
  config.manifest_timeout_s = 0.3;  // default retries: no server ever answered, so no waiting
  const auto t0 = std::chrono::steady_clock::now();
  auto c = client("IGV11", config);
  c->want(allNames());
  ASSERT_TRUE(c->waitUntilLoaded(milliseconds(10000))) << c->missingTiles().size() << " missing";
  EXPECT_LT(std::chrono::steady_clock::now() - t0, milliseconds(3000));
  expectAllIntact(*c);
  EXPECT_EQ(c->stats().fallback_loads, manifest_.tiles.size());
  for (const auto& info : c->heldVersions())
    EXPECT_EQ(info.source.rfind("dir:", 0), 0u) << info.source;
}

TEST_F(MapServiceDds, WithoutServerWaitsTimeOut) {
  auto c = client("IGV12");
  c->want(allNames());
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(c->waitForManifest(milliseconds(300)));
  EXPECT_FALSE(c->waitUntilLoaded(milliseconds(300)));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, milliseconds(1500));
  EXPECT_EQ(c->stats().tiles_loaded, 0u);
}

}  // namespace
}  // namespace duloc::map_service
