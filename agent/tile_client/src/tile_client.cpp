// The tile client's public, thread-safe API (see tile_client.hpp); the worker is in
// tile_client_worker.cpp, the decisions in fetch_scheduler.cpp.
#include "duloc/tile_client/tile_client.hpp"

#include <functional>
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
  if (!config.fallback_dir.empty()) {
    s.fallback = std::make_unique<DirTileTransport>(config.fallback_dir, 1.0, logger);
  }
  const auto now = SchedulerClock::now();
  const std::uint64_t seed = std::hash<std::string>{}(config.client_id) ^
                             static_cast<std::uint64_t>(now.time_since_epoch().count());
  s.scheduler.emplace(config, s.fallback != nullptr, seed, now, s.transport->describe(), logger);
  s.transport->start([&s](map_tiles::TileCatalog c) { s.onCatalog(std::move(c)); },
                     [&s](TileResponse r) { s.onResponse(std::move(r)); });
  s.worker = std::thread([&s] { s.run(); });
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
  impl_->scheduler->setPosition(p_map, v_map);
  impl_->kick = true;
  impl_->cv.notify_all();
}

void TileClient::want(const std::vector<std::string>& names) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->scheduler->want(names);
  impl_->kick = true;
  impl_->cv.notify_all();
}

std::shared_ptr<const HeldTile> TileClient::tile(const std::string& name) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->scheduler->tile(name);
}

std::vector<HeldTileInfo> TileClient::heldVersions() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->scheduler->heldVersions();
}

std::optional<map_tiles::TileCatalog> TileClient::catalog() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->scheduler->catalog();
}

std::vector<std::string> TileClient::missingTiles() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->scheduler->missingTiles();
}

TileClientStats TileClient::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  TileClientStats stats = impl_->scheduler->stats();
  stats.incomplete_replies = impl_->transport->incompleteReplies();
  return stats;
}

std::vector<double> TileClient::fetchLatenciesMs() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->scheduler->fetchLatenciesMs();
}

std::vector<double> TileClient::readyLatenciesMs() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->scheduler->readyLatenciesMs();
}

bool TileClient::waitForManifest(std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->cv.wait_for(lock, timeout,
                            [this] { return impl_->scheduler->catalog().has_value(); });
}

bool TileClient::waitUntilLoaded(std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->cv.wait_for(lock, timeout, [this] { return impl_->scheduler->allLoaded(); });
}

bool TileClient::waitForManifestVersion(std::uint64_t version,
                                        std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(impl_->mutex);
  return impl_->cv.wait_for(lock, timeout, [this, version] {
    const auto& catalog = impl_->scheduler->catalog();
    return catalog && catalog->manifest_version >= version;
  });
}

}  // namespace duloc::tile_client
