// Whole-tile encode and decode: canonical order, zstd, hashes and the caller's expectations.
#include "duloc/map_tiles/tile_codec.hpp"

#include <fmt/format.h>
#include <zstd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <tuple>

#include "duloc/map_tiles/plane_fit.hpp"
#include "duloc/map_tiles/tile_error.hpp"
#include "payload_codec.hpp"
#include "tile_header_codec.hpp"

namespace duloc::map_tiles {

bool operator==(const VoxelPlane& a, const VoxelPlane& b) {
  return a.key == b.key && std::equal(a.centroid, a.centroid + 3, b.centroid) &&
         std::equal(a.normal, a.normal + 3, b.normal) && a.thickness_m == b.thickness_m &&
         a.planarity == b.planarity && a.point_count == b.point_count;
}

namespace {

TileError tileError(TileErrorKind kind, const TileHeader& h, const std::string& message) {
  return TileError(kind, fmt::format("tile {} of map '{}': {}", tileName(h.id), h.map_id, message));
}

// Same arithmetic as tileIdAt(), without its exception for coordinates beyond the grid.
bool inCell(const TilePoint& p, const TileHeader& h) {
  return std::floor(static_cast<double>(p.x) / h.tile_size_m) == static_cast<double>(h.id.ix) &&
         std::floor(static_cast<double>(p.y) / h.tile_size_m) == static_cast<double>(h.id.iy);
}

void checkPoints(const Tile& tile) {
  const TileHeader& h = tile.header;
  for (std::size_t i = 0; i < tile.points.size(); ++i) {
    const TilePoint& p = tile.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
        !std::isfinite(p.intensity)) {
      throw tileError(TileErrorKind::kInvalidArgument, h, fmt::format("point {} is not finite", i));
    }
    if (!inCell(p, h)) {
      throw tileError(TileErrorKind::kInvalidArgument, h,
                      fmt::format("point {} ({}, {}) lies outside the tile cell", i, p.x, p.y));
    }
  }
}

std::vector<std::uint8_t> decompress(const std::uint8_t* data, std::size_t size,
                                     const TileHeader& h) {
  const unsigned long long declared = ZSTD_getFrameContentSize(data, size);
  if (declared != h.raw_bytes) {
    throw tileError(TileErrorKind::kCorruptPayload, h,
                    "zstd frame does not declare the header's payload size");
  }
  std::vector<std::uint8_t> raw(static_cast<std::size_t>(h.raw_bytes));
  const std::size_t got = ZSTD_decompress(raw.data(), raw.size(), data, size);
  if (ZSTD_isError(got) || got != raw.size()) {
    throw tileError(
        TileErrorKind::kCorruptPayload, h,
        std::string("zstd: ") + (ZSTD_isError(got) ? ZSTD_getErrorName(got) : "short payload"));
  }
  return raw;
}

void checkExpectation(const TileHeader& h, const TileExpectation& expect) {
  if (expect.map_id && *expect.map_id != h.map_id) {
    throw tileError(TileErrorKind::kWrongMap, h, fmt::format("expected map '{}'", *expect.map_id));
  }
  if (expect.id && *expect.id != h.id) {
    throw tileError(TileErrorKind::kWrongTile, h,
                    fmt::format("expected tile {}", tileName(*expect.id)));
  }
  if (expect.tile_version && *expect.tile_version != h.tile_version) {
    throw tileError(TileErrorKind::kWrongVersion, h,
                    fmt::format("version {}, expected {}", h.tile_version, *expect.tile_version));
  }
}

}  // namespace

void validateMapId(const std::string& map_id) {
  const bool ok = !map_id.empty() && map_id.size() <= 63 &&
                  std::all_of(map_id.begin(), map_id.end(), [](char c) {
                    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                           (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
                  });
  if (!ok) {
    throw TileError(TileErrorKind::kInvalidArgument,
                    fmt::format("map id '{}' must be 1-63 characters of [A-Za-z0-9_.-]", map_id));
  }
}

void canonicalize(Tile& tile) {
  const double voxel = tile.header.voxel_size_m;
  std::vector<std::pair<VoxelKey, TilePoint>> keyed;
  keyed.reserve(tile.points.size());
  for (const TilePoint& p : tile.points) keyed.emplace_back(voxelKeyOf(p, voxel), p);
  const auto before = [](const auto& a, const auto& b) {
    if (!(a.first == b.first)) return a.first < b.first;
    return std::tie(a.second.x, a.second.y, a.second.z, a.second.intensity) <
           std::tie(b.second.x, b.second.y, b.second.z, b.second.intensity);
  };
  // Tiles pass through here several times (build, content hash, encode): sort only once.
  if (!std::is_sorted(keyed.begin(), keyed.end(), before)) {
    std::sort(keyed.begin(), keyed.end(), before);
    for (std::size_t i = 0; i < keyed.size(); ++i) tile.points[i] = keyed[i].second;
  }
  const auto by_key = [](const VoxelPlane& a, const VoxelPlane& b) { return a.key < b.key; };
  if (!std::is_sorted(tile.planes.begin(), tile.planes.end(), by_key)) {
    std::sort(tile.planes.begin(), tile.planes.end(), by_key);
  }
}

Sha256Digest contentHash(Tile& tile) {
  canonicalize(tile);
  const std::vector<std::uint8_t> raw = detail::encodePayload(tile.points, tile.planes);
  return sha256(raw.data(), raw.size());
}

std::vector<std::uint8_t> encodeTile(Tile& tile, const EncodeOptions& options) {
  TileHeader& h = tile.header;
  validateMapId(h.map_id);
  if (!std::isfinite(h.tile_size_m) || !(h.tile_size_m > 0.0) || !std::isfinite(h.voxel_size_m) ||
      !(h.voxel_size_m > 0.0) || h.tile_version == 0) {
    throw tileError(TileErrorKind::kInvalidArgument, h,
                    "tile and voxel sizes must be finite and > 0, the version >= 1");
  }
  checkPoints(tile);  // before sorting: NaN would break the sort's ordering
  canonicalize(tile);
  h.format_version = kTileFormatVersion;
  h.point_count = tile.points.size();
  h.plane_count = tile.planes.size();
  h.min_z_m = h.max_z_m = 0.0f;
  for (std::size_t i = 0; i < tile.points.size(); ++i) {
    h.min_z_m = i == 0 ? tile.points[i].z : std::min(h.min_z_m, tile.points[i].z);
    h.max_z_m = i == 0 ? tile.points[i].z : std::max(h.max_z_m, tile.points[i].z);
  }
  const std::vector<std::uint8_t> raw = detail::encodePayload(tile.points, tile.planes);
  h.raw_bytes = raw.size();
  h.content_sha256 = sha256(raw.data(), raw.size());
  std::vector<std::uint8_t> payload(ZSTD_compressBound(raw.size()));
  const std::size_t packed =
      ZSTD_compress(payload.data(), payload.size(), raw.data(), raw.size(), options.zstd_level);
  if (ZSTD_isError(packed)) {
    throw tileError(TileErrorKind::kIo, h, std::string("zstd: ") + ZSTD_getErrorName(packed));
  }
  payload.resize(packed);
  h.payload_bytes = payload.size();
  h.payload_sha256 = sha256(payload.data(), payload.size());
  std::vector<std::uint8_t> file = detail::encodeHeader(h);
  file.insert(file.end(), payload.begin(), payload.end());
  return file;
}

Tile decodeTile(const std::uint8_t* data, std::size_t size, const TileExpectation& expect,
                const DecodeLimits& limits) {
  Tile tile;
  tile.header = decodeTileHeader(data, size);
  const TileHeader& h = tile.header;
  checkExpectation(h, expect);  // cheap, and the most telling error when a tile is misplaced
  if (h.raw_bytes > limits.max_raw_bytes) {
    throw tileError(
        TileErrorKind::kTooLarge, h,
        fmt::format("{} payload bytes exceed the limit of {}", h.raw_bytes, limits.max_raw_bytes));
  }
  const std::size_t stored = size - kTileHeaderBytes;
  if (h.payload_bytes > stored) {
    throw tileError(TileErrorKind::kTruncated, h,
                    fmt::format("{} of {} payload bytes present", stored, h.payload_bytes));
  }
  if (h.payload_bytes < stored) {
    throw tileError(TileErrorKind::kCorruptPayload, h,
                    fmt::format("{} bytes after the payload", stored - h.payload_bytes));
  }
  if (expect.file_sha256 && sha256(data, size) != *expect.file_sha256) {
    throw tileError(TileErrorKind::kHashMismatch, h, "file SHA-256 differs from the manifest's");
  }
  const std::uint8_t* payload = data + kTileHeaderBytes;
  if (sha256(payload, stored) != h.payload_sha256) {
    throw tileError(TileErrorKind::kHashMismatch, h, "payload SHA-256 mismatch");
  }
  const std::vector<std::uint8_t> raw = decompress(payload, stored, h);
  if (sha256(raw.data(), raw.size()) != h.content_sha256) {
    throw tileError(TileErrorKind::kHashMismatch, h, "content SHA-256 mismatch");
  }
  detail::decodePayload(raw, h.point_count, h.plane_count, tile);
  for (std::size_t i = 0; i < tile.points.size(); ++i) {
    if (!inCell(tile.points[i], h)) {
      throw tileError(TileErrorKind::kCorruptPayload, h,
                      fmt::format("point {} lies outside the tile cell", i));
    }
  }
  return tile;
}

}  // namespace duloc::map_tiles
