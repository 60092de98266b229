// The vehicle's heartbeat on DDS: a small thread that asserts the liveliness of its pose and health
// writers every period, apart from the estimator that publishes the samples. A reader requesting
// liveliness (the monitor) then tells a vehicle whose estimator is starved of CPU (alive, no
// samples) from one whose process or radio is gone (the lease runs out). stop() ends it: the
// silent-after fault does, as a dead radio would, and so does the destructor.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>

#include "duloc/wire/vehicle_publisher.hpp"

namespace duloc::wire {

struct HeartbeatParams {
  /// [s] between two assertions: a quarter of the writers' lease (kVehicleLeaseS), so three
  /// late wake-ups in a row are still within it.
  double period_s = 0.25;
};

/// Throws std::invalid_argument unless 0 < period_s < kVehicleLeaseS.
void validate(const HeartbeatParams& params);

class LivelinessHeartbeat {
 public:
  /// Starts asserting at once; `publisher` must outlive this object (or its stop()).
  explicit LivelinessHeartbeat(VehiclePublisher& publisher, const HeartbeatParams& params = {});
  ~LivelinessHeartbeat();
  LivelinessHeartbeat(const LivelinessHeartbeat&) = delete;
  LivelinessHeartbeat& operator=(const LivelinessHeartbeat&) = delete;

  /// Ends the heartbeat (idempotent, thread-safe): the writers' liveliness lapses one lease after
  /// their last sample or assertion.
  void stop();
  std::uint64_t assertions() const { return assertions_; }
  std::uint64_t failures() const { return failures_; }

 private:
  void run();

  VehiclePublisher& publisher_;
  HeartbeatParams params_;
  std::atomic<std::uint64_t> assertions_{0};
  std::atomic<std::uint64_t> failures_{0};
  std::mutex mutex_;  ///< guards stopping_
  std::condition_variable wake_;
  std::mutex join_mutex_;
  bool stopping_ = false;
  std::thread thread_;  ///< last: started once everything it uses exists
};

}  // namespace duloc::wire
