// Shared by the map_tiles tests: a temp directory that cleans up, synthetic point sets with a
// known geometry, a minimal binary PCD writer and tile byte surgery.
#pragma once

#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "duloc/map_tiles/tile.hpp"
#include "duloc/map_tiles/tiler.hpp"

namespace duloc::map_tiles::test {

class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("duloc_tiles_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string sub(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// `count` points on the plane through `centre` with unit `normal`, spread uniformly over a
/// square of `extent_m`, with Gaussian noise `sigma_m` along the normal.
inline std::vector<TilePoint> planePoints(const Eigen::Vector3d& centre, Eigen::Vector3d normal,
                                          double extent_m, double sigma_m, int count,
                                          std::uint32_t seed) {
  normal.normalize();
  const Eigen::Vector3d helper =
      std::abs(normal.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d u = normal.cross(helper).normalized();
  const Eigen::Vector3d v = normal.cross(u);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> along(-0.5 * extent_m, 0.5 * extent_m);
  std::normal_distribution<double> noise(0.0, sigma_m);
  std::vector<TilePoint> points;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d p = centre + along(rng) * u + along(rng) * v + noise(rng) * normal;
    points.push_back(TilePoint{static_cast<float>(p.x()), static_cast<float>(p.y()),
                               static_cast<float>(p.z()), static_cast<float>(i % 256)});
  }
  return points;
}

/// A ground-like map: z = small slope + noise over [x0, x1) x [y0, y1), `density` points/m^2.
inline std::vector<TilePoint> groundMap(double x0, double x1, double y0, double y1, double density,
                                        std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  std::normal_distribution<double> noise(0.0, 0.02);
  const auto count = static_cast<std::size_t>((x1 - x0) * (y1 - y0) * density);
  std::vector<TilePoint> points;
  points.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double x = ux(rng), y = uy(rng);
    points.push_back(TilePoint{static_cast<float>(x), static_cast<float>(y),
                               static_cast<float>(0.01 * x + noise(rng)),
                               static_cast<float>(i % 100)});
  }
  return points;
}

/// Binary PCD v0.7 with x y z intensity float fields, as PCL writes it.
inline void writePcd(const std::string& path, const std::vector<TilePoint>& points) {
  std::ofstream out(path, std::ios::binary);
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z intensity\n"
      << "SIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH " << points.size()
      << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points.size() << "\nDATA binary\n";
  out.write(reinterpret_cast<const char*>(points.data()),
            static_cast<std::streamsize>(points.size() * sizeof(TilePoint)));
}

/// A tile of `count` ground points in cell `id` with fitted planes, ready to encode.
inline Tile sampleTile(const TileId& id, int count, std::uint32_t seed,
                       const std::string& map_id = "yard") {
  TilerParams params;
  params.map_id = map_id;
  const double s = params.tile_size_m;
  std::vector<TilePoint> points =
      groundMap(id.ix * s, (id.ix + 1) * s, id.iy * s, (id.iy + 1) * s, count / (s * s), seed);
  Tile tile = buildTile(id, std::move(points), params, 1'797'000'000'000'000'000LL);
  tile.header.tile_version = 3;
  return tile;
}

inline std::vector<std::uint8_t> readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

inline void writeAll(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

}  // namespace duloc::map_tiles::test
