// The tile client's public, thread-safe API and its worker thread (see tile_client.hpp).
#include "duloc/tile_client/tile_client.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "tile_client_impl.hpp"

namespace duloc::tile_client {

void validate(const TileClientConfig& config) {
  if (config.client_id.empty()) throw std::invalid_argument("tile client: client_id is empty");
  validate(config.selection);
  validate(config.retry);
  if (config.max_in_flight == 0)
    throw std::invalid_argument("tile client: max_in_flight must be > 0");
  if (config.memory_budget_bytes == 0)
    throw std::invalid_argument("tile client: memory_budget_bytes must be > 0");
  if (!(config.tick_s > 0.0)) throw std::invalid_argument("tile client: tick_s must be > 0");
  if (!(config.manifest_timeout_s > 0.0))
    throw std::invalid_argument("tile client: manifest_timeout_s must be > 0");
}

TileClient::TileClient(const TileClientConfig& config, std::unique_ptr<TileTransport> transport,
                       const Logger& logger)
    : impl_(std::make_unique<Impl>()) {
  validate(config);
  if (!transport) throw std::invalid_argument("tile client: no transport");
  Impl& s = *impl_;
  s.config = config;
  s.logger = logger;
  s.transport = std::move(transport);
  s.rng = std::hash<std::string>{}(config.client_id) ^
          static_cast<std::uint64_t>(Clock::now().time_since_epoch().count());
  if (!config.fallback_dir.empty()) {
    s.fallback = std::make_unique<DirTileTransport>(config.fallback_dir, 1.0, logger);
  }
  s.transport->start([&s](map_tiles::TileCatalog c) { s.onCatalog(std::move(c)); },
                     [&s](TileResponse r) { s.onResponse(std::move(r)); });
  s.worker = std::thread([&s] {
    std::unique_lock<std::mutex> lock(s.mutex);
    while (!s.stopping) {
      lock.unlock();
      s.tick();
      lock.lock();
      s.cv.wait_for(lock, seconds(s.config.tick_s), [&s] { return s.stopping || s.kick; });
      s.kick = false;
    }
  });
}

TileClient::~TileClient() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->cv.notify_all();
  if (impl_->worker.joinable()) impl_->worker.join();
  impl_->transport->stop();
}

void TileClient::update(const Eigen::Vector3d& p_map, const Eigen::Vector3d& v_map) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->p_map = p_map;
  impl_->v_map = v_map;
  impl_->have_position = true;
  impl_->wanted_dirty = true;
  impl_->kick = true;
  impl_->cv.notify_all();
}

void TileClient::want(const std::vector<std::string>& names) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->explicit_wanted = names;
  impl_->wanted_dirty = true;
  impl_->kick = true;
  impl_->cv.notify_all();
}

std::shared_ptr<const HeldTile> TileClient::tile(const std::string& name) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->held.get(name);
}

std::vector<HeldTileInfo> TileClient::heldVersions() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<HeldTileInfo> out;
  for (const auto& tile : impl_->held.all()) {
    out.push_back({tile->name, tile->version, tile->sha256, tile->source,
                   impl_->outdated.count(tile->name) > 0});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

std::optional<map_tiles::TileCatalog> TileClient::catalog() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->catalog;
}

std::vector<std::string> TileClient::missingTiles() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<std::string> out;
  for (const auto& name : impl_->wanted) {
    if (impl_->needsLoadLocked(name)) out.push_back(name);
  }
  return out;
}

TileClientStats TileClient::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  TileClientStats out = impl_->stats;
  out.held_tiles = impl_->held.size();
  out.held_bytes = impl_->held.bytes();
  return out;
}

std::vector<double> TileClient::fetchLatenciesMs() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->latencies_ms;
}

std::vector<double> TileClient::readyLatenciesMs() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->ready_latencies_ms;
}

bool TileClient::waitForManifest(std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->cv.wait_for(lock, timeout, [this] { return impl_->catalog.has_value(); });
}

bool TileClient::waitUntilLoaded(std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->cv.wait_for(lock, timeout, [this] { return impl_->allLoadedLocked(); });
}

bool TileClient::waitForManifestVersion(std::uint64_t version,
                                        std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->cv.wait_for(lock, timeout, [this, version] {
    return impl_->catalog && impl_->catalog->manifest_version >= version;
  });
}

}  // namespace duloc::tile_client
