// The map server's receiving side: takes tile requests off the DDS reader (in Fast DDS's listener
// thread), drops malformed ones, and queues the rest for the sender thread; and tracks which
// client participants the reply writer has matched, since a reply written before that is lost.
#pragma once

#include <duloc/wire/gen/map_service.h>
#include <fastdds/rtps/common/SampleIdentity.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <map>
#include <mutex>
#include <optional>

#include "duloc/common/logger.hpp"

namespace duloc::map_service {

struct QueuedRequest {
  msg::TileRequest request;
  eprosima::fastrtps::rtps::SampleIdentity identity;  ///< the request sample's, for correlation
  std::chrono::steady_clock::time_point received;
};

struct IntakeCounters {
  std::atomic<std::uint64_t> requests{0};
  std::atomic<std::uint64_t> malformed{0};
  std::atomic<std::uint64_t> queue_full{0};
  std::atomic<std::uint64_t> duplicates{0};
};

// Fast DDS's listener base classes have no virtual destructor; these are final and owned by
// value, never deleted through the base.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"

class RequestIntake final : public eprosima::fastdds::dds::DataReaderListener,
                            public eprosima::fastdds::dds::DataWriterListener {
 public:
  RequestIntake(std::size_t max_queued, const Logger& logger)
      : max_queued_(max_queued), logger_(logger) {}

  // Request reader side.
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override;
  // Reply writer side.
  void on_publication_matched(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::PublicationMatchedStatus& status) override;

  /// Waits up to `timeout` for a request (or wake()); nullopt when none came.
  std::optional<QueuedRequest> next(std::chrono::milliseconds timeout);
  /// Ends any wait in next() (on stop, or when a parked request may now be served).
  void wake();
  /// True when the reply writer has matched a reader of the participant with this prefix.
  bool replyReaderMatched(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const;

  const IntakeCounters& counters() const { return counters_; }

 private:
  std::size_t max_queued_;
  Logger logger_;
  IntakeCounters counters_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<QueuedRequest> queue_;
  bool woken_ = false;
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, int> matched_readers_;
};

#pragma GCC diagnostic pop

}  // namespace duloc::map_service
