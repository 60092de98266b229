// The in-memory manifest (lookup, proximity, DDS message round trip) and the server's request
// checks (malformed, wrong map, unknown tile, version) without any DDS traffic.
#include <gtest/gtest.h>

#include "duloc/map_service/request_check.hpp"
#include "duloc/map_service/tile_bytes_cache.hpp"
#include "duloc/map_tiles/tile_catalog.hpp"
#include "duloc/wire/catalog_msgs.hpp"

namespace duloc::map_service {
namespace {

map_tiles::TileCatalog gridCatalog(int nx, int ny, double size) {
  map_tiles::TileCatalog catalog;
  catalog.map_id = "port";
  catalog.manifest_version = 7;
  catalog.tile_size_m = size;
  for (int ix = nx - 1; ix >= 0; --ix) {  // reverse order: map_tiles::sortEntries must fix it
    for (int iy = 0; iy < ny; ++iy) {
      map_tiles::TileCatalogEntry e;
      e.name = "t_" + std::to_string(ix) + "_" + std::to_string(iy);
      e.ix = ix;
      e.iy = iy;
      e.min_x_m = ix * size;
      e.min_y_m = iy * size;
      e.max_x_m = (ix + 1) * size;
      e.max_y_m = (iy + 1) * size;
      e.version = static_cast<std::uint64_t>(ix + 1);
      e.size_bytes = 1000u + static_cast<std::uint64_t>(iy);
      e.sha256 = std::string(64, static_cast<char>('a' + ix));
      catalog.tiles.push_back(e);
    }
  }
  map_tiles::sortEntries(catalog);
  return catalog;
}

msg::TileRequest request(std::uint64_t id, const std::string& client, const std::string& map,
                         const std::string& tile, std::uint64_t version = 0) {
  msg::TileRequest r;
  r.request_id(id);
  r.client_id(client);
  r.map_id(map);
  r.tile_id(tile);
  r.version(version);
  return r;
}

TEST(TileCatalog, FindsListedTilesOnly) {
  const map_tiles::TileCatalog catalog = gridCatalog(3, 2, 50.0);
  ASSERT_NE(catalog.find("t_2_1"), nullptr);
  EXPECT_EQ(catalog.find("t_2_1")->version, 3u);
  EXPECT_EQ(catalog.find("t_3_0"), nullptr);
  EXPECT_EQ(catalog.find(""), nullptr);
}

TEST(TileCatalog, NamesWithinRadiusNearestFirst) {
  const map_tiles::TileCatalog catalog = gridCatalog(4, 4, 50.0);
  // At (75, 75), the centre of t_1_1: its neighbours' cells are 25 m away, diagonal ones 35 m.
  const auto within_30 = catalog.namesWithin(75.0, 75.0, 30.0);
  ASSERT_EQ(within_30.size(), 5u);
  EXPECT_EQ(within_30.front(), "t_1_1");
  const auto within_40 = catalog.namesWithin(75.0, 75.0, 40.0);
  EXPECT_EQ(within_40.size(), 9u);
  EXPECT_TRUE(catalog.namesWithin(1000.0, 1000.0, 100.0).empty());
  EXPECT_DOUBLE_EQ(map_tiles::squaredDistanceToCell(*catalog.find("t_3_3"), 75.0, 75.0),
                   2.0 * 75.0 * 75.0);
}

TEST(CatalogMsgs, RoundTripKeepsEveryField) {
  map_tiles::TileCatalog catalog = gridCatalog(2, 2, 25.0);
  catalog.server_id = "srv-1";
  const map_tiles::TileCatalog back = wire::fromMsg(wire::toMsg(catalog, 123));
  EXPECT_EQ(back.map_id, catalog.map_id);
  EXPECT_EQ(back.manifest_version, catalog.manifest_version);
  EXPECT_EQ(back.tile_size_m, catalog.tile_size_m);
  EXPECT_EQ(back.server_id, "srv-1");
  ASSERT_EQ(back.tiles.size(), catalog.tiles.size());
  for (std::size_t i = 0; i < back.tiles.size(); ++i) {
    EXPECT_EQ(back.tiles[i].name, catalog.tiles[i].name);
    EXPECT_EQ(back.tiles[i].version, catalog.tiles[i].version);
    EXPECT_EQ(back.tiles[i].sha256, catalog.tiles[i].sha256);
    EXPECT_EQ(back.tiles[i].size_bytes, catalog.tiles[i].size_bytes);
    EXPECT_EQ(back.tiles[i].max_y_m, catalog.tiles[i].max_y_m);
  }
}

TEST(RequestCheck, MalformedRequestsNamed) {
  EXPECT_EQ(malformedReason(request(1, "IGV01", "port", "t_0_0")), "");
  EXPECT_EQ(malformedReason(request(1, "IGV01", "", "t_0_0")), "");  // map id optional
  EXPECT_NE(malformedReason(request(0, "IGV01", "port", "t_0_0")).find("request_id"),
            std::string::npos);
  EXPECT_NE(malformedReason(request(1, "", "port", "t_0_0")).find("client_id"), std::string::npos);
  EXPECT_NE(malformedReason(request(1, "IGV01", "port", "")).find("tile_id"), std::string::npos);
  EXPECT_NE(malformedReason(request(1, "IGV 01", "port", "t_0_0")).find("client_id"),
            std::string::npos);
  EXPECT_NE(malformedReason(request(1, "IGV01", "port", "../etc/passwd")).find("tile_id"),
            std::string::npos);
  EXPECT_NE(malformedReason(request(1, "IGV01", std::string(65, 'm'), "t_0_0")).find("map_id"),
            std::string::npos);
}

TEST(RequestCheck, VerdictsAgainstCatalog) {
  const map_tiles::TileCatalog catalog = gridCatalog(3, 1, 50.0);
  const auto ok = checkRequest(request(1, "IGV01", "port", "t_1_0"), catalog);
  EXPECT_EQ(ok.status, msg::TILE_OK);
  ASSERT_NE(ok.entry, nullptr);
  EXPECT_EQ(ok.entry->version, 2u);
  EXPECT_EQ(checkRequest(request(1, "IGV01", "", "t_1_0", 1), catalog).status,
            msg::TILE_OK);  // older: latest
  EXPECT_EQ(checkRequest(request(1, "IGV01", "port", "t_1_0", 3), catalog).status,
            msg::TILE_NOT_FOUND);
  EXPECT_EQ(checkRequest(request(1, "IGV01", "port", "t_9_0"), catalog).status,
            msg::TILE_NOT_FOUND);
  const auto other = checkRequest(request(1, "IGV01", "harbour", "t_1_0"), catalog);
  EXPECT_EQ(other.status, msg::TILE_BAD_REQUEST);
  EXPECT_NE(other.message.find("harbour"), std::string::npos);
}

map_tiles::TileBytes bytesOf(std::size_t n, std::uint8_t fill) {
  return std::make_shared<const std::vector<std::uint8_t>>(n, fill);
}

TEST(TileBytesCache, EvictsLeastRecentlyUsedWithinBudget) {
  TileBytesCache cache(300);
  cache.put("a", 1, bytesOf(100, 1));
  cache.put("b", 1, bytesOf(100, 2));
  cache.put("c", 1, bytesOf(100, 3));
  ASSERT_NE(cache.get("a", 1), nullptr);  // a is now the most recent
  cache.put("d", 1, bytesOf(100, 4));     // evicts b
  EXPECT_EQ(cache.get("b", 1), nullptr);
  EXPECT_NE(cache.get("a", 1), nullptr);
  EXPECT_EQ(cache.bytes(), 300u);
  EXPECT_EQ(cache.get("a", 2), nullptr);  // other version: miss
  cache.put("a", 2, bytesOf(50, 5));      // replaces a v1
  EXPECT_EQ(cache.get("a", 1), nullptr);
  EXPECT_EQ(cache.bytes(), 250u);
  cache.put("huge", 1, bytesOf(301, 6));  // larger than the budget: not kept
  EXPECT_EQ(cache.get("huge", 1), nullptr);
  EXPECT_EQ(cache.size(), 3u);
}

}  // namespace
}  // namespace duloc::map_service
