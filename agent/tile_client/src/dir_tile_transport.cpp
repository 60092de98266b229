// Local-directory tile transport (see dir_tile_transport.hpp).
#include "duloc/tile_client/dir_tile_transport.hpp"

#include <chrono>
#include <utility>

namespace duloc::tile_client {

DirTileTransport::DirTileTransport(const std::filesystem::path& dir, double poll_interval_s,
                                   const Logger& logger)
    : dir_(dir), poll_interval_s_(poll_interval_s), logger_(logger), source_(dir, logger) {}

DirTileTransport::~DirTileTransport() { stop(); }

void DirTileTransport::start(CatalogHandler on_catalog, ResponseHandler on_response) {
  stop();
  on_catalog_ = std::move(on_catalog);
  on_response_ = std::move(on_response);
  stopping_ = false;
  thread_ = std::thread([this] { loop(); });
}

void DirTileTransport::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool DirTileTransport::send(std::uint64_t request_id, const std::string& map_id,
                            const std::string& name, std::uint64_t version) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return false;
    queue_.push_back(Request{request_id, map_id, name, version});
  }
  cv_.notify_one();
  return true;
}

TileResponse DirTileTransport::answer(std::uint64_t request_id, const std::string& map_id,
                                      const std::string& name, std::uint64_t version) const {
  TileResponse response;
  response.request_id = request_id;
  response.name = name;
  response.source = describe();
  const map_tiles::TileCatalog catalog = source_.catalog();
  response.map_id = catalog.map_id;
  const map_tiles::TileCatalogEntry* entry = catalog.find(name);
  if (!map_id.empty() && map_id != catalog.map_id) {
    response.status = ReplyStatus::kBadRequest;
    response.message = "directory holds map '" + catalog.map_id + "'";
  } else if (entry == nullptr || version > entry->version) {
    response.status = ReplyStatus::kNotFound;
    response.message = "tile " + name + " not in " + dir_.string();
  } else {
    response.version = entry->version;
    response.sha256 = entry->sha256;
    try {
      response.data = source_.readTile(name, entry->version);
    } catch (const map_tiles::TileSourceError& e) {
      response.status = ReplyStatus::kUnavailable;
      response.message = e.what();
    }
  }
  return response;
}

void DirTileTransport::loop() {
  on_catalog_(source_.catalog());
  auto next_poll = std::chrono::steady_clock::now();
  const auto poll = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(poll_interval_s_));
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    cv_.wait_until(lock, next_poll, [this] { return stopping_ || !queue_.empty(); });
    if (stopping_) break;
    if (queue_.empty()) {
      lock.unlock();
      try {
        if (source_.refresh()) on_catalog_(source_.catalog());
      } catch (const map_tiles::TileSourceError& e) {
        logger_.error("{}", e.what());
      }
      next_poll = std::chrono::steady_clock::now() + poll;
      lock.lock();
      continue;
    }
    Request request = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    on_response_(answer(request.request_id, request.map_id, request.name, request.version));
    lock.lock();
  }
}

}  // namespace duloc::tile_client
