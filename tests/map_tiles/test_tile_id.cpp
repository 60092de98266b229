// Tile grid indices, bounds and names.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "duloc/map_tiles/tile_id.hpp"

namespace duloc::map_tiles {
namespace {

TEST(TileId, FloorsNegativeCoordinates) {
  EXPECT_EQ(tileIdAt(0.0, 0.0, 50.0), (TileId{0, 0}));
  EXPECT_EQ(tileIdAt(49.999, 50.0, 50.0), (TileId{0, 1}));
  EXPECT_EQ(tileIdAt(-0.001, -50.0, 50.0), (TileId{-1, -1}));
  EXPECT_EQ(tileIdAt(-50.001, 125.0, 50.0), (TileId{-2, 2}));
  EXPECT_EQ(tileIdAt(7.5, -7.5, 2.5), (TileId{3, -3}));
}

TEST(TileId, RejectsBadSizesAndOffGridCoordinates) {
  EXPECT_THROW(tileIdAt(1.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(tileIdAt(1.0, 1.0, -5.0), std::invalid_argument);
  EXPECT_THROW(tileIdAt(1e300, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(tileIdAt(std::nan(""), 1.0, 50.0), std::invalid_argument);
}

TEST(TileId, BoundsContainTheirPoints) {
  for (const double x : {-123.4, -50.0, 0.0, 12.0, 99.9}) {
    const TileId id = tileIdAt(x, -x, 50.0);
    const TileBounds b = tileBounds(id, 50.0);
    EXPECT_LE(b.min_x, x);
    EXPECT_LT(x, b.max_x);
    EXPECT_LE(b.min_y, -x);
    EXPECT_LT(-x, b.max_y);
    EXPECT_DOUBLE_EQ(b.max_x - b.min_x, 50.0);
  }
}

TEST(TileId, NamesAreSignedPaddedAndRoundTrip) {
  EXPECT_EQ(tileName(TileId{3, -2}), "t_+0003_-0002");
  EXPECT_EQ(tileName(TileId{0, 0}), "t_+0000_+0000");
  EXPECT_EQ(tileName(TileId{-12345, 7}), "t_-12345_+0007");
  for (const TileId id : {TileId{3, -2}, TileId{-1, 0}, TileId{2147483647, -2147483647 - 1}}) {
    EXPECT_EQ(parseTileName(tileName(id)), id) << tileName(id);
  }
}

TEST(TileId, RejectsTextThatIsNotATileName) {
  for (const char* bad :
       {"", "t_", "t_+0003", "t_0003_+0002", "t_+003_+0002", "x_+0003_+0002", "t_+0003_+0002.tile",
        "t_+00a3_+0002", "t_+99999999999_+0000", "t_+00003_+0002", "../t_+0003_+0002"}) {
    EXPECT_THROW(parseTileName(bad), std::invalid_argument) << bad;
  }
}

TEST(TileId, OrderAndHashDistinguishCells) {
  EXPECT_LT((TileId{-1, 5}), (TileId{0, -5}));
  EXPECT_LT((TileId{0, -5}), (TileId{0, 4}));
  EXPECT_NE(TileIdHash{}(TileId{1, 2}), TileIdHash{}(TileId{2, 1}));
}

}  // namespace
}  // namespace duloc::map_tiles
