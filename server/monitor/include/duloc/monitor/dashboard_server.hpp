// The dashboard's HTTP server (cpp-httplib): the JSON feed (GET /api/fleet, /api/alerts,
// /api/tiles), a Server-Sent Events stream of the same (GET /api/stream, ~2 Hz), a vehicle's
// recorded history (GET /api/history, when given a HistorySource) and the static page of
// server/dashboard/. It only reads through the callbacks it is given; bind() then run()
// (blocking, on its own thread) until stop().
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "duloc/common/logger.hpp"
#include "duloc/monitor/fleet_snapshot.hpp"
#include "duloc/monitor/monitor_store.hpp"

namespace duloc::monitor {

struct DashboardConfig {
  std::string bind_address = "127.0.0.1";  ///< loopback unless the operator opens it
  int port = 8080;                         ///< 0: any free port (see DashboardServer::port())
  std::string static_dir;                  ///< index.html, dashboard.js, dashboard.css
  double stream_hz = 2.0;                  ///< [Hz] events per second on /api/stream
};

/// Throws std::invalid_argument naming the field at fault.
void validate(const DashboardConfig& config);

using SnapshotSource = std::function<FleetSnapshot()>;
/// A vehicle's record from the monitor's store; may throw (the server answers 500 and logs it).
using HistorySource = std::function<VehicleHistory(const HistoryQuery&)>;

class DashboardServer {
 public:
  /// Without `history`, GET /api/history answers 503 (the monitor keeps no store).
  DashboardServer(const DashboardConfig& config, SnapshotSource source, const Logger& logger = {},
                  HistorySource history = {});
  ~DashboardServer();
  DashboardServer(const DashboardServer&) = delete;
  DashboardServer& operator=(const DashboardServer&) = delete;

  /// Binds the socket; returns the port. Throws std::runtime_error naming address and port when
  /// it cannot.
  int bind();
  /// Serves until stop() (call bind() first).
  void run();
  /// Thread-safe; open streams end within one stream period.
  void stop();
  int port() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duloc::monitor
