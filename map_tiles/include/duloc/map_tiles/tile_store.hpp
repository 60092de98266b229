// The embedded tile store: a directory holding manifest.json and one file per tile version
// ("t_+0003_-0002.v000004.tile"). Every write is atomic (temp file + rename), and the manifest
// is written only after the tiles it names are durable (one syncfs at commit), so a crash never
// leaves a torn tile or a manifest naming one. A manifest only ever names files
// that are complete; the files of the previous manifest are kept one generation so a reader
// holding it (a map server mid-reload) can still serve them. Any number of readers; one writer,
// which holds a StoreWriteLock (tileMap() does).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "duloc/common/atomic_file.hpp"
#include "duloc/common/logger.hpp"
#include "duloc/map_tiles/manifest.hpp"
#include "duloc/map_tiles/tile.hpp"
#include "duloc/map_tiles/tile_codec.hpp"
#include "duloc/map_tiles/tile_error.hpp"
#include "duloc/map_tiles/tile_id.hpp"

namespace duloc::map_tiles {

constexpr const char* kManifestFileName = "manifest.json";

/// One problem verify() found.
struct TileProblem {
  std::string tile;  ///< tile name (or the file name for stray/unlisted files)
  TileErrorKind kind;
  std::string message;
};

struct VerifyReport {
  std::size_t tiles_checked = 0;
  std::vector<TileProblem> problems;
  /// Tile files no entry names: the previous generation (kept for readers mid-reload) or
  /// leftovers of an interrupted run; harmless, removed by the next commit.
  std::vector<std::string> unlisted_files;
  bool ok() const { return problems.empty(); }
};

/// kNow (durable on return) or kDeferred (the caller makes it durable: syncFilesystem +
/// syncDirectory).
using FileSync = files::FileSync;

/// files::writeFileAtomic (temp file in the same directory, (fsync,) rename(, fsync of the
/// directory)) with its failures as TileError(kIo) naming the path; on failure the old file is
/// intact and the temp file removed.
void writeFileAtomic(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes,
                     FileSync sync = FileSync::kNow);

/// fsync of a directory: makes the renames done in it durable. Throws TileError(kIo).
void syncDirectory(const std::filesystem::path& dir);

/// syncfs() of the filesystem holding `dir`: one call makes every deferred write durable, where
/// an fsync per tile would cost a disk flush each (a 400-tile port store: ~14 s). Throws
/// TileError(kIo).
void syncFilesystem(const std::filesystem::path& dir);

/// Whole file; throws TileError(kIo / kNotFound) naming the path.
std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path);

/// One writer per store at a time: an exclusive advisory lock (flock) on DIR/.writer.lock, held
/// for the object's lifetime and released by the kernel if the process dies. Throws
/// TileError(kIo) naming the directory when another writer holds it (no waiting).
class StoreWriteLock {
 public:
  explicit StoreWriteLock(const std::filesystem::path& dir);
  ~StoreWriteLock();
  StoreWriteLock(const StoreWriteLock&) = delete;
  StoreWriteLock& operator=(const StoreWriteLock&) = delete;

 private:
  int fd_ = -1;
};

class TileStore {
 public:
  /// Opens the store in `dir`, reading its manifest; throws TileError naming the directory or
  /// manifest at fault.
  static TileStore open(const std::filesystem::path& dir, Logger logger = {});

  /// Creates `dir` (if needed) with an empty manifest (version 0, not written until commit());
  /// opens the existing store instead when `dir` already has a manifest of the same map id and
  /// grid, and throws TileError(kWrongMap / kInvalidArgument) when it has another.
  static TileStore openOrCreate(const std::filesystem::path& dir, const std::string& map_id,
                                double tile_size_m, double voxel_size_m, Logger logger = {});

  const std::filesystem::path& directory() const { return dir_; }
  /// The committed manifest plus any staged (written but not yet committed) tiles.
  const Manifest& manifest() const { return manifest_; }

  /// The tile file's bytes exactly as listed in the manifest, checked against its size and
  /// SHA-256 (TileError kHashMismatch otherwise); kNotFound for an unlisted id.
  std::vector<std::uint8_t> readTileBytes(const TileId& id) const;

  /// readTileBytes() + decodeTile() checked against the manifest's map id, id and version.
  Tile readTile(const TileId& id) const;

  /// Stages `tile` (whose map id and grid must be the store's): when its content hash equals the
  /// listed tile's and that file is intact, nothing is written and false is returned; otherwise
  /// (a damaged file is rewritten too) the tile gets the
  /// version of the coming commit (committed manifest version + 1, so a tile's versions only
  /// ever rise, even across removal and re-adding), its creation time (now, unless set), is
  /// written atomically under a new file name and listed in the in-memory manifest, and true is
  /// returned. Readers see it only after commit().
  bool putTile(Tile tile, const EncodeOptions& options = {});

  /// Stages removal of a tile from the manifest (its file goes at a later commit).
  void removeTile(const TileId& id);

  /// True when putTile()/removeTile() staged a change not yet committed.
  bool dirty() const { return dirty_; }

  /// When dirty: bumps the manifest version, writes manifest.json atomically, then deletes tile
  /// files (and temp files of interrupted writes) that neither the new nor the replaced manifest
  /// names. Returns the manifest version.
  std::uint64_t commit();

  /// Re-reads manifest.json (e.g. after duloc-tiler changed the store under a running server);
  /// returns true when its version differs from the one held. Drops staged changes.
  bool reload();

  /// Checks every listed tile (file present, size, file hash, decode, map id, id, version and
  /// content hash as listed) and reports tile files no manifest entry names.
  VerifyReport verify() const;

  std::filesystem::path pathOf(const ManifestEntry& entry) const { return dir_ / entry.file; }

 private:
  TileStore(std::filesystem::path dir, Manifest manifest, Logger logger);
  void removeUnreferencedFiles(const Manifest& replaced) const;

  std::filesystem::path dir_;
  Manifest manifest_;   ///< committed + staged
  Manifest committed_;  ///< as in manifest.json
  bool dirty_ = false;
  Logger logger_;
};

}  // namespace duloc::map_tiles
