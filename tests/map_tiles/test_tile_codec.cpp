// Tile encode/decode: exact round trips, canonical order, and rejection of truncated, corrupt,
// garbage, wrong-map, wrong-tile, wrong-version and hostile (self-consistent but lying) tiles.
#include <gtest/gtest.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "duloc/map_tiles/tile_codec.hpp"
#include "duloc/map_tiles/tile_error.hpp"
#include "payload_codec.hpp"
#include "tile_header_codec.hpp"
#include "tiles_test_support.hpp"

namespace duloc::map_tiles {
namespace {

using test::sampleTile;

TileErrorKind decodeError(const std::vector<std::uint8_t>& bytes, const TileExpectation& e = {},
                          const DecodeLimits& limits = {}) {
  try {
    decodeTile(bytes, e, limits);
  } catch (const TileError& error) {
    EXPECT_NE(std::string(error.what()), "");
    return error.kind();
  }
  ADD_FAILURE() << "decodeTile accepted the bytes";
  return TileErrorKind::kIo;
}

// A tile with any header and payload content, hashes made consistent: what a hostile or buggy
// writer could produce, which the hashes alone cannot catch.
std::vector<std::uint8_t> forge(TileHeader h, const std::vector<std::uint8_t>& raw) {
  std::vector<std::uint8_t> payload(ZSTD_compressBound(raw.size()));
  payload.resize(ZSTD_compress(payload.data(), payload.size(), raw.data(), raw.size(), 1));
  h.content_sha256 = sha256(raw.data(), raw.size());
  h.payload_sha256 = sha256(payload.data(), payload.size());
  h.payload_bytes = payload.size();
  std::vector<std::uint8_t> file = detail::encodeHeader(h);
  file.insert(file.end(), payload.begin(), payload.end());
  return file;
}

TEST(TileCodec, RoundTripKeepsEveryPointPlaneAndHeaderField) {
  Tile tile = sampleTile(TileId{3, -2}, 20000, 1);
  ASSERT_GT(tile.planes.size(), 100u);
  const std::vector<std::uint8_t> bytes = encodeTile(tile);
  const Tile back = decodeTile(bytes);
  EXPECT_EQ(back.points, tile.points);
  EXPECT_EQ(back.planes, tile.planes);
  const TileHeader& h = back.header;
  EXPECT_EQ(h.map_id, "yard");
  EXPECT_EQ(h.id, (TileId{3, -2}));
  EXPECT_EQ(h.tile_version, 3u);
  EXPECT_EQ(h.created_ns, 1'797'000'000'000'000'000LL);
  EXPECT_EQ(h.point_count, tile.points.size());
  EXPECT_EQ(h.plane_count, tile.planes.size());
  EXPECT_DOUBLE_EQ(h.tile_size_m, 50.0);
  EXPECT_DOUBLE_EQ(h.voxel_size_m, 1.0);
  EXPECT_EQ(h.content_sha256, tile.header.content_sha256);
  EXPECT_EQ(bytes.size(), kTileHeaderBytes + h.payload_bytes);
  EXPECT_LT(h.payload_bytes, h.raw_bytes);  // zstd earns its place
  const auto [lo, hi] =
      std::minmax_element(tile.points.begin(), tile.points.end(),
                          [](const TilePoint& a, const TilePoint& b) { return a.z < b.z; });
  EXPECT_EQ(h.min_z_m, lo->z);
  EXPECT_EQ(h.max_z_m, hi->z);
  EXPECT_EQ(decodeTileHeader(bytes.data(), kTileHeaderBytes).point_count, h.point_count);
}

// The byte layout map_tiles/README.md documents (other languages read tiles from it).
TEST(TileCodec, HeaderLayoutIsTheDocumentedOne) {
  Tile tile = sampleTile(TileId{-7, 12}, 3000, 12);
  const std::vector<std::uint8_t> b = encodeTile(tile);
  const auto at = [&](std::size_t offset, auto value) {
    std::memcpy(&value, b.data() + offset, sizeof(value));
    return value;
  };
  EXPECT_EQ(std::memcmp(b.data(), "DLTILE\0\1", 8), 0);
  EXPECT_EQ(at(8, std::uint16_t{}), 1);
  EXPECT_EQ(at(10, std::uint16_t{}), 256);
  EXPECT_EQ(at(12, std::uint32_t{}), 1u);
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(b.data() + 16)), "yard");
  EXPECT_EQ(at(80, std::int32_t{}), -7);
  EXPECT_EQ(at(84, std::int32_t{}), 12);
  EXPECT_EQ(at(88, double{}), 50.0);
  EXPECT_EQ(at(96, double{}), 1.0);
  EXPECT_EQ(at(104, std::uint64_t{}), 3u);
  EXPECT_EQ(at(112, std::int64_t{}), 1'797'000'000'000'000'000LL);
  EXPECT_EQ(at(120, std::uint64_t{}), tile.points.size());
  EXPECT_EQ(at(128, std::uint64_t{}), tile.planes.size());
  EXPECT_EQ(at(136, float{}), tile.header.min_z_m);
  EXPECT_EQ(at(140, float{}), tile.header.max_z_m);
  EXPECT_EQ(at(144, std::uint64_t{}), tile.points.size() * 16 + tile.planes.size() * 48);
  EXPECT_EQ(at(152, std::uint64_t{}), b.size() - 256);
  EXPECT_EQ(std::memcmp(b.data() + 160, tile.header.content_sha256.data(), 32), 0);
  const Sha256Digest payload = sha256(b.data() + 256, b.size() - 256);
  EXPECT_EQ(std::memcmp(b.data() + 192, payload.data(), 32), 0);
  const Sha256Digest header = sha256(b.data(), 224);
  EXPECT_EQ(std::memcmp(b.data() + 224, header.data(), 32), 0);
  // Payload: x column first, byte plane by byte plane; then 48-byte plane records.
  std::vector<std::uint8_t> raw(at(144, std::uint64_t{}));
  ASSERT_EQ(ZSTD_decompress(raw.data(), raw.size(), b.data() + 256, b.size() - 256), raw.size());
  const std::size_t n = tile.points.size();
  std::uint8_t x1[4];
  for (std::size_t k = 0; k < 4; ++k) x1[k] = raw[k * n + 1];
  float x = 0.0f;
  std::memcpy(&x, x1, 4);
  EXPECT_EQ(x, tile.points[1].x);
  std::int32_t vx = 0;
  std::memcpy(&vx, raw.data() + 16 * n + 48, 4);
  EXPECT_EQ(vx, tile.planes[1].key.x);
}

TEST(TileCodec, EmptyTileRoundTrips) {
  Tile tile;
  tile.header.map_id = "m";
  tile.header.id = TileId{-1, -1};
  const Tile back = decodeTile(encodeTile(tile));
  EXPECT_TRUE(back.points.empty());
  EXPECT_TRUE(back.planes.empty());
  EXPECT_EQ(back.header.id, (TileId{-1, -1}));
}

TEST(TileCodec, InputOrderDoesNotChangeTheBytes) {
  Tile a = sampleTile(TileId{0, 0}, 5000, 2);
  Tile b = a;
  std::mt19937 rng(7);
  std::shuffle(b.points.begin(), b.points.end(), rng);
  std::shuffle(b.planes.begin(), b.planes.end(), rng);
  EXPECT_EQ(encodeTile(a), encodeTile(b));
  EXPECT_EQ(contentHash(a), contentHash(b));
  b.points[10].z += 0.001f;
  EXPECT_NE(contentHash(a), contentHash(b));
}

TEST(TileCodec, EncodeRejectsBadInput) {
  Tile tile = sampleTile(TileId{0, 0}, 100, 3);
  Tile bad_id = tile;
  bad_id.header.map_id = "bad/id";
  Tile nan_point = tile;
  nan_point.points[5].y = std::nanf("");
  Tile outside = tile;
  outside.points[5].x = 50.0f;
  Tile version0 = tile;
  version0.header.tile_version = 0;
  for (Tile* t : {&bad_id, &nan_point, &outside, &version0}) {
    try {
      encodeTile(*t);
      ADD_FAILURE() << "encoded a bad tile";
    } catch (const TileError& e) {
      EXPECT_EQ(e.kind(), TileErrorKind::kInvalidArgument) << e.what();
    }
  }
}

TEST(TileCodec, EveryTruncationIsRejected) {
  Tile tile = sampleTile(TileId{1, 1}, 2000, 4);
  const std::vector<std::uint8_t> bytes = encodeTile(tile);
  for (std::size_t size = 0; size < bytes.size(); size += std::max<std::size_t>(1, size / 7)) {
    const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<long>(size));
    EXPECT_EQ(decodeError(cut), TileErrorKind::kTruncated) << size;
  }
  std::vector<std::uint8_t> longer = bytes;
  longer.push_back(0);
  EXPECT_EQ(decodeError(longer), TileErrorKind::kCorruptPayload);
}

TEST(TileCodec, FlippedBitsAreCaughtWhereverTheyAre) {
  Tile tile = sampleTile(TileId{1, 1}, 2000, 5);
  const std::vector<std::uint8_t> bytes = encodeTile(tile);
  for (std::size_t at = 0; at < bytes.size(); at += 13) {
    std::vector<std::uint8_t> bad = bytes;
    bad[at] ^= 0x10;
    const TileErrorKind kind = decodeError(bad);
    if (at < 8) {
      EXPECT_EQ(kind, TileErrorKind::kBadMagic) << at;
    } else if (at < 10) {
      EXPECT_EQ(kind, TileErrorKind::kUnsupportedFormat) << at;
    } else if (at < kTileHeaderBytes) {
      EXPECT_EQ(kind, TileErrorKind::kCorruptHeader) << at;
    } else {
      EXPECT_EQ(kind, TileErrorKind::kHashMismatch) << at;
    }
  }
}

TEST(TileCodec, GarbageIsRejected) {
  std::mt19937 rng(11);
  for (const std::size_t size : {0, 1, 255, 256, 257, 4096}) {
    std::vector<std::uint8_t> junk(size);
    for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
    const TileErrorKind kind = decodeError(junk);
    EXPECT_TRUE(kind == TileErrorKind::kTruncated || kind == TileErrorKind::kBadMagic) << size;
  }
}

TEST(TileCodec, ExpectationsNameTheMismatch) {
  Tile tile = sampleTile(TileId{2, 5}, 500, 6);
  const std::vector<std::uint8_t> bytes = encodeTile(tile);
  TileExpectation ok{std::string("yard"), TileId{2, 5}, 3u, sha256(bytes.data(), bytes.size())};
  EXPECT_NO_THROW(decodeTile(bytes, ok));
  TileExpectation map = ok;
  map.map_id = "port";
  EXPECT_EQ(decodeError(bytes, map), TileErrorKind::kWrongMap);
  TileExpectation id = ok;
  id.id = TileId{2, 4};
  EXPECT_EQ(decodeError(bytes, id), TileErrorKind::kWrongTile);
  TileExpectation version = ok;
  version.tile_version = 4u;
  EXPECT_EQ(decodeError(bytes, version), TileErrorKind::kWrongVersion);
  TileExpectation file = ok;
  file.file_sha256->at(0) ^= 1;
  EXPECT_EQ(decodeError(bytes, file), TileErrorKind::kHashMismatch);
  try {
    decodeTile(bytes, map);
  } catch (const TileError& e) {
    EXPECT_NE(std::string(e.what()).find("t_+0002_+0005"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("port"), std::string::npos) << e.what();
  }
}

TEST(TileCodec, AnotherFormatVersionIsRefusedBeforeAnythingElse) {
  Tile tile = sampleTile(TileId{0, 0}, 100, 7);
  std::vector<std::uint8_t> bytes = encodeTile(tile);
  bytes[8] = 2;  // format version 2, header hash left stale on purpose
  EXPECT_EQ(decodeError(bytes), TileErrorKind::kUnsupportedFormat);
  tile.header.format_version = 2;
  EXPECT_EQ(decodeError(forge(tile.header, detail::encodePayload(tile.points, tile.planes))),
            TileErrorKind::kUnsupportedFormat);
}

TEST(TileCodec, ForgedTilesWithConsistentHashesAreStillChecked) {
  Tile tile = sampleTile(TileId{0, 0}, 20000, 8);
  ASSERT_GE(tile.planes.size(), 2u);
  encodeTile(tile);  // fills counts and sizes
  const TileHeader h = tile.header;
  EXPECT_NO_THROW(decodeTile(forge(h, detail::encodePayload(tile.points, tile.planes))));

  TileHeader lying = h;  // counts that do not add up to the payload size
  lying.point_count += 1;
  EXPECT_EQ(decodeError(forge(lying, detail::encodePayload(tile.points, tile.planes))),
            TileErrorKind::kCorruptHeader);

  TileHeader huge = h;  // counts that add up, to 16 TB
  huge.point_count = std::uint64_t{1} << 40;
  huge.raw_bytes = huge.point_count * 16 + huge.plane_count * 48;
  EXPECT_EQ(decodeError(forge(huge, detail::encodePayload(tile.points, tile.planes))),
            TileErrorKind::kTooLarge);

  TileHeader short_raw = h;  // the zstd frame holds less than the header declares
  short_raw.point_count -= 1;
  short_raw.raw_bytes -= 16;
  EXPECT_EQ(decodeError(forge(short_raw, detail::encodePayload(tile.points, tile.planes))),
            TileErrorKind::kCorruptPayload);

  std::vector<TilePoint> nan_points = tile.points;
  nan_points[3].z = std::nanf("");
  EXPECT_EQ(decodeError(forge(h, detail::encodePayload(nan_points, tile.planes))),
            TileErrorKind::kCorruptPayload);

  std::vector<TilePoint> outside = tile.points;
  outside[3].x = -1.0f;
  EXPECT_EQ(decodeError(forge(h, detail::encodePayload(outside, tile.planes))),
            TileErrorKind::kCorruptPayload);

  std::vector<VoxelPlane> bad_normal = tile.planes;
  bad_normal[0].normal[0] = 0.5f;
  EXPECT_EQ(decodeError(forge(h, detail::encodePayload(tile.points, bad_normal))),
            TileErrorKind::kCorruptPayload);

  std::vector<VoxelPlane> unsorted = tile.planes;
  std::swap(unsorted[0], unsorted[1]);
  EXPECT_EQ(decodeError(forge(h, detail::encodePayload(tile.points, unsorted))),
            TileErrorKind::kCorruptPayload);
}

TEST(TileCodec, DecodeLimitBoundsTheAllocation) {
  Tile tile = sampleTile(TileId{0, 0}, 5000, 9);
  const std::vector<std::uint8_t> bytes = encodeTile(tile);
  DecodeLimits tight;
  tight.max_raw_bytes = tile.header.raw_bytes - 1;
  EXPECT_EQ(decodeError(bytes, {}, tight), TileErrorKind::kTooLarge);
  tight.max_raw_bytes = tile.header.raw_bytes;
  EXPECT_NO_THROW(decodeTile(bytes, {}, tight));
}

TEST(TileCodec, MapIdRules) {
  EXPECT_NO_THROW(validateMapId("port-2026.12.13_a"));
  EXPECT_NO_THROW(validateMapId(std::string(63, 'a')));
  for (const std::string& bad : {std::string(), std::string(64, 'a'), std::string("a b"),
                                 std::string("a/b"), std::string("ü")}) {
    EXPECT_THROW(validateMapId(bad), TileError) << bad;
  }
}

TEST(Sha256, KnownDigestAndHexRoundTrip) {
  const std::string abc = "abc";
  const Sha256Digest d = sha256(reinterpret_cast<const std::uint8_t*>(abc.data()), abc.size());
  EXPECT_EQ(toHex(d), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256FromHex(toHex(d)), d);
  EXPECT_THROW(sha256FromHex("abc"), TileError);
  EXPECT_THROW(sha256FromHex(std::string(64, 'g')), TileError);
}

}  // namespace
}  // namespace duloc::map_tiles
