// TileSource over the directory tile store of map_tiles/ (manifest.json + tile files): the thin
// adapter between the store's manifest and the service's catalog.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "duloc/common/logger.hpp"
#include "duloc/map_tiles/manifest.hpp"
#include "duloc/map_tiles/tile_source.hpp"
#include "duloc/map_tiles/tile_store.hpp"

namespace duloc::map_tiles {

/// The service's view of a store manifest.
TileCatalog toCatalog(const map_tiles::Manifest& manifest);

class StoreTileSource final : public TileSource {
 public:
  /// Opens the store; throws TileSourceError naming the directory when it has no valid manifest.
  explicit StoreTileSource(const std::filesystem::path& dir, const Logger& logger = {});

  TileCatalog catalog() const override;
  std::vector<std::uint8_t> readTile(const std::string& name, std::uint64_t version) const override;
  bool refresh() override;

 private:
  /// Size and modification time of manifest.json: re-parsing is skipped while they are unchanged.
  struct Stamp {
    std::uintmax_t size = 0;
    std::filesystem::file_time_type mtime{};
    bool operator==(const Stamp& other) const { return size == other.size && mtime == other.mtime; }
  };
  Stamp manifestStamp() const;

  std::filesystem::path dir_;
  mutable std::mutex mutex_;
  std::unique_ptr<map_tiles::TileStore> store_;
  TileCatalog catalog_;
  Stamp stamp_;
  Logger logger_;
};

}  // namespace duloc::map_tiles
