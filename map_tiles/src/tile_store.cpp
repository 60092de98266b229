// The directory tile store: staging, atomic commit, garbage collection, reload and verify.
#include "duloc/map_tiles/tile_store.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <set>

namespace duloc::map_tiles {
namespace {

namespace fs = std::filesystem;

StampNs nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

Manifest readManifest(const fs::path& dir) {
  const fs::path path = dir / kManifestFileName;
  const std::vector<std::uint8_t> bytes = readFileBytes(path);
  return manifestFromJson(std::string(bytes.begin(), bytes.end()), path.string());
}

ManifestEntry entryFor(const Tile& tile, const std::vector<std::uint8_t>& file) {
  const TileHeader& h = tile.header;
  ManifestEntry e;
  e.id = h.id;
  e.name = tileName(h.id);
  e.file = tileFileName(h.id, h.tile_version);
  e.bounds = tileBounds(h.id, h.tile_size_m);
  e.min_z_m = h.min_z_m;
  e.max_z_m = h.max_z_m;
  e.version = h.tile_version;
  e.size_bytes = file.size();
  e.sha256 = toHex(sha256(file.data(), file.size()));
  e.content_sha256 = toHex(h.content_sha256);
  e.point_count = h.point_count;
  e.plane_count = h.plane_count;
  e.created_ns = h.created_ns;
  return e;
}

bool isStoreFile(const std::string& name) {
  const bool tile = name.size() > 5 && name.compare(name.size() - 5, 5, ".tile") == 0;
  const bool temp = !name.empty() && name[0] == '.' && name.find(".tmp.") != std::string::npos;
  return tile || temp;
}

// The listed fields a decoded tile must agree with.
void checkAgainstEntry(const Tile& tile, const ManifestEntry& e) {
  const TileHeader& h = tile.header;
  if (toHex(h.content_sha256) != e.content_sha256 || h.point_count != e.point_count ||
      h.plane_count != e.plane_count || h.created_ns != e.created_ns) {
    throw TileError(TileErrorKind::kBadManifest,
                    fmt::format("{}: the tile's content hash, counts or creation time differ "
                                "from the manifest's",
                                e.file));
  }
}

}  // namespace

TileStore::TileStore(fs::path dir, Manifest manifest, Logger logger)
    : dir_(std::move(dir)),
      manifest_(manifest),
      committed_(std::move(manifest)),
      logger_(std::move(logger)) {}

TileStore TileStore::open(const fs::path& dir, Logger logger) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw TileError(TileErrorKind::kNotFound, dir.string() + ": tile store directory not found");
  }
  return TileStore(dir, readManifest(dir), std::move(logger));
}

TileStore TileStore::openOrCreate(const fs::path& dir, const std::string& map_id,
                                  double tile_size_m, double voxel_size_m, Logger logger) {
  validateMapId(map_id);
  std::error_code ec;
  if (fs::exists(dir / kManifestFileName, ec)) {
    TileStore store = open(dir, std::move(logger));
    const Manifest& m = store.manifest();
    if (m.map_id != map_id) {
      throw TileError(
          TileErrorKind::kWrongMap,
          fmt::format("{}: the store holds map '{}', not '{}'", dir.string(), m.map_id, map_id));
    }
    if (m.tile_size_m != tile_size_m || m.voxel_size_m != voxel_size_m) {
      throw TileError(
          TileErrorKind::kInvalidArgument,
          fmt::format("{}: the store has {} m tiles and {} m voxels, asked for {} "
                      "and {}",
                      dir.string(), m.tile_size_m, m.voxel_size_m, tile_size_m, voxel_size_m));
    }
    return store;
  }
  fs::create_directories(dir, ec);
  if (ec) throw TileError(TileErrorKind::kIo, dir.string() + ": " + ec.message());
  Manifest m;
  m.map_id = map_id;
  m.tile_size_m = tile_size_m;
  m.voxel_size_m = voxel_size_m;
  return TileStore(dir, std::move(m), std::move(logger));
}

std::vector<std::uint8_t> TileStore::readTileBytes(const TileId& id) const {
  const ManifestEntry* e = manifest_.find(id);
  if (e == nullptr) {
    throw TileError(TileErrorKind::kNotFound,
                    fmt::format("{}: tile {} is not in the manifest", dir_.string(), tileName(id)));
  }
  const fs::path path = pathOf(*e);
  std::vector<std::uint8_t> bytes = readFileBytes(path);
  if (bytes.size() != e->size_bytes) {
    throw TileError(
        bytes.size() < e->size_bytes ? TileErrorKind::kTruncated : TileErrorKind::kCorruptPayload,
        fmt::format("{}: {} bytes, the manifest lists {}", path.string(), bytes.size(),
                    e->size_bytes));
  }
  if (toHex(sha256(bytes.data(), bytes.size())) != e->sha256) {
    throw TileError(TileErrorKind::kHashMismatch,
                    path.string() + ": file SHA-256 differs from the manifest's");
  }
  return bytes;
}

Tile TileStore::readTile(const TileId& id) const {
  const std::vector<std::uint8_t> bytes = readTileBytes(id);
  const ManifestEntry& e = *manifest_.find(id);
  TileExpectation expect;
  expect.map_id = manifest_.map_id;
  expect.id = id;
  expect.tile_version = e.version;
  try {
    Tile tile = decodeTile(bytes, expect);
    checkAgainstEntry(tile, e);
    return tile;
  } catch (const TileError& error) {
    throw TileError(error.kind(), pathOf(e).string() + ": " + error.what());
  }
}

bool TileStore::putTile(Tile tile, const EncodeOptions& options) {
  TileHeader& h = tile.header;
  if (h.map_id != manifest_.map_id) {
    throw TileError(TileErrorKind::kWrongMap,
                    fmt::format("{}: tile {} is of map '{}', the store holds '{}'", dir_.string(),
                                tileName(h.id), h.map_id, manifest_.map_id));
  }
  if (h.tile_size_m != manifest_.tile_size_m || h.voxel_size_m != manifest_.voxel_size_m) {
    throw TileError(TileErrorKind::kInvalidArgument,
                    fmt::format("{}: tile {} is on another grid than the store", dir_.string(),
                                tileName(h.id)));
  }
  const ManifestEntry* listed = manifest_.find(h.id);
  if (listed != nullptr && listed->content_sha256 == toHex(contentHash(tile))) {
    try {
      readTileBytes(h.id);  // same content and an intact file: nothing to do
      return false;
    } catch (const TileError& e) {
      logger_.warn("rewriting {}: {}", listed->name, e.what());  // repairs a damaged file
    }
  }
  h.tile_version = committed_.manifest_version + 1;
  if (h.created_ns == 0) h.created_ns = nowNs();
  const std::vector<std::uint8_t> file = encodeTile(tile, options);
  const ManifestEntry entry = entryFor(tile, file);
  // Made durable once at commit(), before the manifest that names this file.
  map_tiles::writeFileAtomic(pathOf(entry), file, FileSync::kDeferred);  // not files:: (ADL)
  auto it = std::lower_bound(manifest_.tiles.begin(), manifest_.tiles.end(), entry.id,
                             [](const ManifestEntry& e, const TileId& k) { return e.id < k; });
  if (it != manifest_.tiles.end() && it->id == entry.id) {
    *it = entry;
  } else {
    manifest_.tiles.insert(it, entry);
  }
  dirty_ = true;
  logger_.debug("staged {} v{} ({} bytes)", entry.name, entry.version, entry.size_bytes);
  return true;
}

void TileStore::removeTile(const TileId& id) {
  auto it = std::find_if(manifest_.tiles.begin(), manifest_.tiles.end(),
                         [&](const ManifestEntry& e) { return e.id == id; });
  if (it == manifest_.tiles.end()) return;
  manifest_.tiles.erase(it);
  dirty_ = true;
}

std::uint64_t TileStore::commit() {
  if (!dirty_) return committed_.manifest_version;
  manifest_.manifest_version = committed_.manifest_version + 1;
  manifest_.updated_ns = nowNs();
  const std::string json = manifestToJson(manifest_);
  // The staged tiles' data and renames are durable before a manifest names them.
  syncFilesystem(dir_);
  syncDirectory(dir_);
  writeFileAtomic(dir_ / kManifestFileName, std::vector<std::uint8_t>(json.begin(), json.end()));
  const Manifest replaced = std::move(committed_);
  committed_ = manifest_;
  dirty_ = false;
  removeUnreferencedFiles(replaced);
  logger_.info("committed manifest v{} ({} tiles)", manifest_.manifest_version,
               manifest_.tiles.size());
  return manifest_.manifest_version;
}

void TileStore::removeUnreferencedFiles(const Manifest& replaced) const {
  std::set<std::string> keep;
  for (const ManifestEntry& e : manifest_.tiles) keep.insert(e.file);
  for (const ManifestEntry& e : replaced.tiles) keep.insert(e.file);
  std::error_code ec;
  for (const fs::directory_entry& f : fs::directory_iterator(dir_, ec)) {
    const std::string name = f.path().filename().string();
    if (isStoreFile(name) && keep.count(name) == 0) {
      std::error_code remove_ec;
      fs::remove(f.path(), remove_ec);
      if (remove_ec) logger_.warn("could not remove {}: {}", name, remove_ec.message());
    }
  }
}

bool TileStore::reload() {
  Manifest fresh = readManifest(dir_);
  const bool changed = fresh.manifest_version != committed_.manifest_version;
  committed_ = fresh;
  manifest_ = std::move(fresh);
  dirty_ = false;
  return changed;
}

VerifyReport TileStore::verify() const {
  VerifyReport report;
  std::set<std::string> listed;
  for (const ManifestEntry& e : manifest_.tiles) {
    listed.insert(e.file);
    ++report.tiles_checked;
    try {
      readTile(e.id);
    } catch (const TileError& error) {
      report.problems.push_back(TileProblem{e.name, error.kind(), error.what()});
    } catch (const std::exception& error) {
      report.problems.push_back(TileProblem{e.name, TileErrorKind::kIo, error.what()});
    }
  }
  std::error_code ec;
  for (const fs::directory_entry& f : fs::directory_iterator(dir_, ec)) {
    const std::string name = f.path().filename().string();
    if (isStoreFile(name) && listed.count(name) == 0) report.unlisted_files.push_back(name);
  }
  std::sort(report.unlisted_files.begin(), report.unlisted_files.end());
  return report;
}

}  // namespace duloc::map_tiles
