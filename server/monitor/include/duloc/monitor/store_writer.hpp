// Writes what the monitor records to its MonitorStore without stalling the monitor's tick: the
// tick hands over its FleetRecord (a move under a short lock); a writer thread of its own writes
// what has gathered once per flush_interval_s in one transaction, and applies the retention at
// start and every retention_every_s. A process killed with SIGKILL loses at most what gathered
// since the last flush: flush_interval_s plus the one tick it waited in the model.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "duloc/common/logger.hpp"
#include "duloc/monitor/monitor_store.hpp"

namespace duloc::monitor {

struct StoreWriterParams {
  double flush_interval_s = 1.0;      ///< [s] written this often (the SIGKILL loss bound)
  double retention_every_s = 3600.0;  ///< [s] retention runs at start and this often
  RetentionParams retention;
  /// Rows held at most while the store fails to write; beyond, the pending pose samples are
  /// dropped first, then everything pending (counted and logged).
  std::size_t max_pending = 200000;
};

/// Throws std::invalid_argument naming the field at fault.
void validate(const StoreWriterParams& params);

struct StoreWriterStats {
  std::uint64_t flushes = 0;       ///< transactions written
  std::uint64_t rows_written = 0;  ///< alerts, events and pose samples
  std::uint64_t failures = 0;      ///< flushes that threw (their rows kept for the next one)
  std::uint64_t rows_dropped = 0;  ///< rows given up beyond max_pending
  std::uint64_t retention_runs = 0;
};

class StoreWriter {
 public:
  /// Applies the retention once (so the caller loads a trimmed store), then starts the thread.
  StoreWriter(MonitorStore& store, const StoreWriterParams& params, const Logger& logger = {});
  /// stop().
  ~StoreWriter();
  StoreWriter(const StoreWriter&) = delete;
  StoreWriter& operator=(const StoreWriter&) = delete;

  /// Thread-safe and cheap: queues `record` for the next flush.
  void submit(FleetRecord&& record);
  /// Writes what is queued and ends the thread; later submits are dropped.
  void stop();
  StoreWriterStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duloc::monitor
