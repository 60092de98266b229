// Encoding and checked decoding of the fixed tile header. The format version is checked before
// the header hash because another version may lay the header out differently.
#include "tile_header_codec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "byte_io.hpp"
#include "duloc/map_tiles/tile_codec.hpp"
#include "duloc/map_tiles/tile_error.hpp"

namespace duloc::map_tiles {
namespace detail {
namespace {

constexpr std::uint8_t kMagic[8] = {'D', 'L', 'T', 'I', 'L', 'E', 0, 1};
constexpr std::size_t kMapIdBytes = 64;
constexpr std::size_t kHashedHeaderBytes = kTileHeaderBytes - 32;

TileError headerError(TileErrorKind kind, const std::string& message) {
  return TileError(kind, "tile header: " + message);
}

std::string readMapId(ByteReader& reader) {
  const std::uint8_t* field = reader.take(kMapIdBytes);
  const auto* end = std::find(field, field + kMapIdBytes, std::uint8_t{0});
  if (end == field + kMapIdBytes ||
      std::any_of(end, field + kMapIdBytes, [](std::uint8_t b) { return b != 0; })) {
    throw headerError(TileErrorKind::kCorruptHeader, "map id field is not NUL padded");
  }
  std::string map_id(reinterpret_cast<const char*>(field), static_cast<std::size_t>(end - field));
  try {
    validateMapId(map_id);
  } catch (const TileError& e) {
    throw headerError(TileErrorKind::kCorruptHeader, e.what());
  }
  return map_id;
}

void checkSizes(const TileHeader& h) {
  if (!std::isfinite(h.tile_size_m) || !(h.tile_size_m > 0.0) || !std::isfinite(h.voxel_size_m) ||
      !(h.voxel_size_m > 0.0)) {
    throw headerError(TileErrorKind::kCorruptHeader,
                      fmt::format("tile size {} m / voxel size {} m must be finite and > 0",
                                  h.tile_size_m, h.voxel_size_m));
  }
  if (h.tile_version == 0) throw headerError(TileErrorKind::kCorruptHeader, "tile version 0");
  if (!std::isfinite(h.min_z_m) || !std::isfinite(h.max_z_m) || h.min_z_m > h.max_z_m) {
    throw headerError(TileErrorKind::kCorruptHeader, "z range is not finite and ordered");
  }
  // Bounding the counts first keeps the products below from overflowing.
  constexpr std::uint64_t kMaxCount = std::uint64_t{1} << 40;
  if (h.point_count > kMaxCount || h.plane_count > kMaxCount ||
      h.raw_bytes != h.point_count * kPointRecordBytes + h.plane_count * kPlaneRecordBytes) {
    throw headerError(TileErrorKind::kCorruptHeader,
                      fmt::format("{} points and {} planes do not make {} payload bytes",
                                  h.point_count, h.plane_count, h.raw_bytes));
  }
}

}  // namespace

std::vector<std::uint8_t> encodeHeader(const TileHeader& h) {
  std::vector<std::uint8_t> out;
  out.reserve(kTileHeaderBytes);
  ByteWriter w(out);
  w.putBytes(kMagic, sizeof(kMagic));
  w.put<std::uint16_t>(h.format_version);
  w.put<std::uint16_t>(static_cast<std::uint16_t>(kTileHeaderBytes));
  w.put<std::uint32_t>(kCompressionZstd);
  w.putBytes(reinterpret_cast<const std::uint8_t*>(h.map_id.data()), h.map_id.size());
  w.putZeros(kMapIdBytes - h.map_id.size());
  w.put<std::int32_t>(h.id.ix);
  w.put<std::int32_t>(h.id.iy);
  w.put<double>(h.tile_size_m);
  w.put<double>(h.voxel_size_m);
  w.put<std::uint64_t>(h.tile_version);
  w.put<std::int64_t>(h.created_ns);
  w.put<std::uint64_t>(h.point_count);
  w.put<std::uint64_t>(h.plane_count);
  w.put<float>(h.min_z_m);
  w.put<float>(h.max_z_m);
  w.put<std::uint64_t>(h.raw_bytes);
  w.put<std::uint64_t>(h.payload_bytes);
  w.putBytes(h.content_sha256.data(), h.content_sha256.size());
  w.putBytes(h.payload_sha256.data(), h.payload_sha256.size());
  const Sha256Digest header_hash = sha256(out.data(), out.size());
  w.putBytes(header_hash.data(), header_hash.size());
  return out;
}

}  // namespace detail

TileHeader decodeTileHeader(const std::uint8_t* data, std::size_t size) {
  using detail::headerError;
  if (size < kTileHeaderBytes) {
    throw headerError(TileErrorKind::kTruncated,
                      fmt::format("{} bytes, a tile has at least {}", size, kTileHeaderBytes));
  }
  detail::ByteReader r(data, kTileHeaderBytes, "tile header");
  if (std::memcmp(r.take(sizeof(detail::kMagic)), detail::kMagic, sizeof(detail::kMagic)) != 0) {
    throw headerError(TileErrorKind::kBadMagic, "not a DuLoc tile (bad magic)");
  }
  TileHeader h;
  h.format_version = r.get<std::uint16_t>();
  if (h.format_version != kTileFormatVersion) {
    throw headerError(TileErrorKind::kUnsupportedFormat,
                      fmt::format("format version {}, this build reads version {}",
                                  h.format_version, kTileFormatVersion));
  }
  const Sha256Digest expected = sha256(data, detail::kHashedHeaderBytes);
  if (std::memcmp(expected.data(), data + detail::kHashedHeaderBytes, expected.size()) != 0) {
    throw headerError(TileErrorKind::kCorruptHeader, "header SHA-256 mismatch");
  }
  if (r.get<std::uint16_t>() != kTileHeaderBytes ||
      r.get<std::uint32_t>() != detail::kCompressionZstd) {
    throw headerError(TileErrorKind::kCorruptHeader, "unknown header size or compression");
  }
  h.map_id = detail::readMapId(r);
  h.id.ix = r.get<std::int32_t>();
  h.id.iy = r.get<std::int32_t>();
  h.tile_size_m = r.get<double>();
  h.voxel_size_m = r.get<double>();
  h.tile_version = r.get<std::uint64_t>();
  h.created_ns = r.get<std::int64_t>();
  h.point_count = r.get<std::uint64_t>();
  h.plane_count = r.get<std::uint64_t>();
  h.min_z_m = r.get<float>();
  h.max_z_m = r.get<float>();
  h.raw_bytes = r.get<std::uint64_t>();
  h.payload_bytes = r.get<std::uint64_t>();
  std::memcpy(h.content_sha256.data(), r.take(32), 32);
  std::memcpy(h.payload_sha256.data(), r.take(32), 32);
  detail::checkSizes(h);
  return h;
}

}  // namespace duloc::map_tiles
