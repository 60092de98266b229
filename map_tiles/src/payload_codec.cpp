// Point and plane records of the tile payload, with value checks on the way in: the payload
// hash only proves the bytes are what some writer wrote, not that the writer was ours.
#include "payload_codec.hpp"

#include <fmt/format.h>

#include <cmath>

#include "byte_io.hpp"
#include "tile_header_codec.hpp"

namespace duloc::map_tiles::detail {
namespace {

TileError payloadError(const std::string& message) {
  return TileError(TileErrorKind::kCorruptPayload, "tile payload: " + message);
}

bool allFinite(const float* values, int count) {
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}

VoxelPlane readPlane(ByteReader& r, std::uint64_t index) {
  VoxelPlane plane;
  plane.key.vx = r.get<std::int32_t>();
  plane.key.vy = r.get<std::int32_t>();
  plane.key.vz = r.get<std::int32_t>();
  for (float& c : plane.centroid) c = r.get<float>();
  for (float& n : plane.normal) n = r.get<float>();
  plane.thickness_m = r.get<float>();
  plane.planarity = r.get<float>();
  plane.point_count = r.get<std::uint32_t>();
  const double norm = std::sqrt(double{plane.normal[0]} * plane.normal[0] +
                                double{plane.normal[1]} * plane.normal[1] +
                                double{plane.normal[2]} * plane.normal[2]);
  if (!allFinite(plane.centroid, 3) || !allFinite(plane.normal, 3) ||
      !std::isfinite(norm) || std::abs(norm - 1.0) > 1e-3 || !std::isfinite(plane.thickness_m) ||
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
  ByteWriter w(raw);
  for (const TilePoint& p : points) {
    w.put<float>(p.x);
    w.put<float>(p.y);
    w.put<float>(p.z);
    w.put<float>(p.intensity);
  }
  for (const VoxelPlane& plane : planes) {
    w.put<std::int32_t>(plane.key.vx);
    w.put<std::int32_t>(plane.key.vy);
    w.put<std::int32_t>(plane.key.vz);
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
  tile.points.resize(static_cast<std::size_t>(point_count));
  for (std::size_t i = 0; i < tile.points.size(); ++i) {
    TilePoint& p = tile.points[i];
    p.x = r.get<float>();
    p.y = r.get<float>();
    p.z = r.get<float>();
    p.intensity = r.get<float>();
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
