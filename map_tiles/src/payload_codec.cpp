// Point and plane records of the tile payload, with value checks on the way in: the payload
// hash only proves the bytes are what some writer wrote, not that the writer was ours.
#include "payload_codec.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>

#include "byte_io.hpp"
#include "tile_header_codec.hpp"

namespace duloc::map_tiles::detail {
namespace {

TileError payloadError(const std::string& message) {
  return TileError(TileErrorKind::kCorruptPayload, "tile payload: " + message);
}

// Points are stored as columns (all x, all y, all z, all intensity) and each column byte-plane
// by byte-plane: neighbouring points share their high bytes, so zstd finds long runs that the
// interleaved x y z i records hide. On ground-like tiles a 1 MB file then holds ~100 k points
// instead of ~79 k (zstd level 3), and encoding is faster because zstd has less to search.
constexpr std::size_t kPointFields = 4;

float field(const TilePoint& p, std::size_t f) {
  return f == 0 ? p.x : (f == 1 ? p.y : (f == 2 ? p.z : p.intensity));
}

void shufflePoints(const std::vector<TilePoint>& points, std::uint8_t* out) {
  const std::size_t n = points.size();
  for (std::size_t f = 0; f < kPointFields; ++f) {
    std::uint8_t* column = out + f * n * sizeof(float);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint8_t bytes[sizeof(float)];
      const float value = field(points[i], f);
      std::memcpy(bytes, &value, sizeof(float));
      for (std::size_t b = 0; b < sizeof(float); ++b) column[b * n + i] = bytes[b];
    }
  }
}

void unshufflePoints(const std::uint8_t* in, std::size_t n, std::vector<TilePoint>& points) {
  points.resize(n);
  for (std::size_t f = 0; f < kPointFields; ++f) {
    const std::uint8_t* column = in + f * n * sizeof(float);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint8_t bytes[sizeof(float)];
      for (std::size_t b = 0; b < sizeof(float); ++b) bytes[b] = column[b * n + i];
      float value;
      std::memcpy(&value, bytes, sizeof(float));
      TilePoint& p = points[i];
      (f == 0 ? p.x : (f == 1 ? p.y : (f == 2 ? p.z : p.intensity))) = value;
    }
  }
}

bool allFinite(const float* values, int count) {
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

VoxelPlane readPlane(ByteReader& r, std::uint64_t index) {
  VoxelPlane plane;
  plane.key.x = r.get<std::int32_t>();
  plane.key.y = r.get<std::int32_t>();
  plane.key.z = r.get<std::int32_t>();
  for (float& c : plane.centroid) c = r.get<float>();
  for (float& n : plane.normal) n = r.get<float>();
  plane.thickness_m = r.get<float>();
  plane.planarity = r.get<float>();
  plane.point_count = r.get<std::uint32_t>();
  const double norm = std::sqrt(double{plane.normal[0]} * plane.normal[0] +
                                double{plane.normal[1]} * plane.normal[1] +
                                double{plane.normal[2]} * plane.normal[2]);
  if (!allFinite(plane.centroid, 3) || !allFinite(plane.normal, 3) || !std::isfinite(norm) ||
      std::abs(norm - 1.0) > 1e-3 || !std::isfinite(plane.thickness_m) ||
      plane.thickness_m < 0.0f || !(plane.planarity >= 0.0f && plane.planarity <= 1.0f)) {
    throw payloadError(fmt::format("plane {} has non-finite or out-of-range values", index));
  }
  return plane;
}

}  // namespace

std::vector<std::uint8_t> encodePayload(const std::vector<TilePoint>& points,
                                        const std::vector<VoxelPlane>& planes) {
  std::vector<std::uint8_t> raw;
  raw.reserve(points.size() * kPointRecordBytes + planes.size() * kPlaneRecordBytes);
  raw.resize(points.size() * kPointRecordBytes);
  shufflePoints(points, raw.data());
  ByteWriter w(raw);
  for (const VoxelPlane& plane : planes) {
    w.put<std::int32_t>(plane.key.x);
    w.put<std::int32_t>(plane.key.y);
    w.put<std::int32_t>(plane.key.z);
    for (const float c : plane.centroid) w.put<float>(c);
    for (const float n : plane.normal) w.put<float>(n);
    w.put<float>(plane.thickness_m);
    w.put<float>(plane.planarity);
    w.put<std::uint32_t>(plane.point_count);
  }
  return raw;
}

void decodePayload(const std::vector<std::uint8_t>& raw, std::uint64_t point_count,
                   std::uint64_t plane_count, Tile& tile) {
  ByteReader r(raw.data(), raw.size(), "tile payload");
  const auto points = static_cast<std::size_t>(point_count);
  unshufflePoints(r.take(points * kPointRecordBytes), points, tile.points);
  for (std::size_t i = 0; i < tile.points.size(); ++i) {
    const TilePoint& p = tile.points[i];
    const float values[4] = {p.x, p.y, p.z, p.intensity};
    if (!allFinite(values, 4)) throw payloadError(fmt::format("point {} is not finite", i));
  }
  tile.planes.reserve(static_cast<std::size_t>(plane_count));
  for (std::uint64_t i = 0; i < plane_count; ++i) {
    tile.planes.push_back(readPlane(r, i));
    if (i > 0 && !(tile.planes[i - 1].key < tile.planes[i].key)) {
      throw payloadError(fmt::format("plane {} is out of voxel order", i));
    }
  }
  if (r.remaining() != 0) throw payloadError("bytes left after the last plane");
}

}  // namespace duloc::map_tiles::detail
