// Writes the fuzzers' seed corpora: real tiles (empty, sparse, with planes, odd ids and map
// ids) into DIR/tile and real manifests into DIR/manifest. Built with the project's compiler.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "duloc/map_tiles/tile_store.hpp"
#include "duloc/map_tiles/tiler.hpp"

namespace {

namespace fs = std::filesystem;
namespace mt = duloc::map_tiles;

// A small deterministic scene in cell `id`: a ground patch and a wall, `n` points each.
std::vector<mt::TilePoint> scene(const mt::TileId& id, double size, int n) {
  std::vector<mt::TilePoint> points;
  for (int i = 0; i < n; ++i) {
    const double a = std::fmod(i * 0.618034, 1.0), b = std::fmod(i * 0.414214, 1.0);
    const double x = (id.ix + 0.1 + 0.3 * a) * size, y = (id.iy + 0.1 + 0.3 * b) * size;
    points.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(0.01 * a),
                      static_cast<float>(i % 7)});
    points.push_back({static_cast<float>((id.ix + 0.5) * size), static_cast<float>(y),
                      static_cast<float>(3.0 * a), 1.0f});
  }
  return points;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seed_corpus DIR\n");
    return 2;
  }
  const fs::path dir = argv[1];
  fs::remove_all(dir);
  fs::create_directories(dir / "tile");
  fs::create_directories(dir / "manifest");
  const struct {
    mt::TileId id;
    double size;
    int n;
    const char* map_id;
  } seeds[] = {{{0, 0}, 50.0, 0, "m"},
               {{-3, 2}, 50.0, 3, "yard"},
               {{7, -1}, 10.0, 40, "port-1.2"},
               {{1, 1}, 5.0, 120, "yard"}};
  for (const auto& s : seeds) {
    mt::TilerParams params;
    params.map_id = s.map_id;
    params.tile_size_m = s.size;
    mt::Tile tile =
        mt::buildTile(s.id, scene(s.id, s.size, s.n), params, 1'797'000'000'000'000'000);
    const std::vector<std::uint8_t> bytes = mt::encodeTile(tile);
    std::ofstream(dir / "tile" / (mt::tileName(s.id) + ".tile"), std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  }
  mt::TilerParams params;
  params.map_id = "yard";
  params.tile_size_m = 5.0;
  mt::tileMap(scene({0, 0}, 5.0, 30), (dir / "store").string(), params);
  fs::copy_file(dir / "store" / mt::kManifestFileName, dir / "manifest" / "store.json");
  fs::remove_all(dir / "store");
  std::ofstream(dir / "manifest" / "empty.json")
      << "{\"format_version\":1,\"map_id\":\"m\","
      << "\"manifest_version\":0,\"tile_size_m\":50,"
      << "\"voxel_size_m\":1,\"updated_ns\":0,\"tiles\":[]}";
  std::printf("seed corpus in %s\n", dir.c_str());
  return 0;
}
