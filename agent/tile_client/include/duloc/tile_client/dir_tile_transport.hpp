// TileTransport over a local tile directory (--map-server dir:tiles/, or the fallback when the
// map server cannot be reached): answers requests from the store on its own thread and reports
// a new manifest when the directory is re-tiled.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "duloc/common/logger.hpp"
#include "duloc/map_tiles/store_tile_source.hpp"
#include "duloc/tile_client/tile_transport.hpp"

namespace duloc::tile_client {

class DirTileTransport final : public TileTransport {
 public:
  /// Opens the store; throws map_tiles::TileSourceError naming the directory when it is bad.
  explicit DirTileTransport(const std::filesystem::path& dir, double poll_interval_s = 1.0,
                            const Logger& logger = {});
  ~DirTileTransport() override;

  void start(CatalogHandler on_catalog, ResponseHandler on_response) override;
  void stop() override;
  bool ready() const override { return true; }
  bool send(std::uint64_t request_id, const std::string& map_id, const std::string& name,
            std::uint64_t version) override;
  std::string describe() const override { return "dir:" + dir_.string(); }

  /// The store's current manifest (no thread involved).
  map_tiles::TileCatalog catalog() const { return source_.catalog(); }
  /// Answers one request at once, on the caller's thread.
  TileResponse answer(std::uint64_t request_id, const std::string& map_id, const std::string& name,
                      std::uint64_t version) const;

 private:
  struct Request {
    std::uint64_t request_id;
    std::string map_id;
    std::string name;
    std::uint64_t version;
  };
  void loop();

  std::filesystem::path dir_;
  double poll_interval_s_;
  Logger logger_;
  map_tiles::StoreTileSource source_;
  CatalogHandler on_catalog_;
  ResponseHandler on_response_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Request> queue_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace duloc::tile_client
