// The vehicle's liveliness heartbeat (see liveliness_heartbeat.hpp).
#include "duloc/wire/liveliness_heartbeat.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "duloc/wire/fleet_qos.hpp"

namespace duloc::wire {

void validate(const HeartbeatParams& params) {
  if (!std::isfinite(params.period_s) || params.period_s <= 0.0 ||
      params.period_s >= kVehicleLeaseS) {
    throw std::invalid_argument("heartbeat period_s must be > 0 and below the writers' " +
                                std::to_string(kVehicleLeaseS) + " s lease");
  }
}

LivelinessHeartbeat::LivelinessHeartbeat(VehiclePublisher& publisher, const HeartbeatParams& params)
    : publisher_(publisher), params_(params) {
  validate(params_);
  thread_ = std::thread([this] { run(); });
}

LivelinessHeartbeat::~LivelinessHeartbeat() { stop(); }

void LivelinessHeartbeat::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  // Joined by the first caller; a second one (the destructor after stop()) finds it joined.
  std::lock_guard<std::mutex> lock(join_mutex_);
  if (thread_.joinable()) thread_.join();
}

void LivelinessHeartbeat::run() {
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(params_.period_s));
  auto next = std::chrono::steady_clock::now();
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    ++(publisher_.assertLiveliness() ? assertions_ : failures_);
    lock.lock();
    // On schedule, but after a late wake-up (a starved host) from now: no burst of assertions.
    next = std::max(next + period, std::chrono::steady_clock::now());
    wake_.wait_until(lock, next, [this] { return stopping_; });
  }
}

}  // namespace duloc::wire
