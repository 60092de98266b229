// Receiving side of the map server (see request_intake.hpp).
#include "request_intake.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>

#include <algorithm>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "duloc/map_service/request_check.hpp"

namespace duloc::map_service {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

void RequestIntake::on_data_available(dds::DataReader* reader) {
  msg::TileRequest request;
  dds::SampleInfo info;
  while (reader->take_next_sample(&request, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    if (const std::string why = malformedReason(request); !why.empty()) {
      counters_.malformed.fetch_add(1);
      logger_.warn("malformed tile request dropped: {}", why);
      continue;
    }
    counters_.requests.fetch_add(1);
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.size() >= max_queued_) {
      counters_.queue_full.fetch_add(1);
      continue;
    }
    // A client retrying while its first request still waits here: one reply serves both (the
    // client accepts a reply to any of its attempts), so the retry is not queued again.
    const bool duplicate = std::any_of(queue_.begin(), queue_.end(), [&](const QueuedRequest& q) {
      return q.request.tile_id() == request.tile_id() && q.request.version() == request.version() &&
             q.request.map_id() == request.map_id() &&
             q.request.client_id() == request.client_id() &&
             q.identity.writer_guid() == info.sample_identity.writer_guid();
    });
    if (duplicate) {
      counters_.duplicates.fetch_add(1);
      continue;
    }
    queue_.push_back(
        QueuedRequest{request, info.sample_identity, std::chrono::steady_clock::now()});
    cv_.notify_one();
  }
}

void RequestIntake::on_subscription_matched(dds::DataReader* /*reader*/,
                                            const dds::SubscriptionMatchedStatus& status) {
  logger_.debug("request reader: {} client writer(s) matched", status.current_count);
}

void RequestIntake::on_publication_matched(dds::DataWriter* /*writer*/,
                                           const dds::PublicationMatchedStatus& status) {
  const auto guid = eprosima::fastrtps::rtps::iHandle2GUID(status.last_subscription_handle);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    int& count = matched_readers_[guid.guidPrefix];
    count += status.current_count_change > 0 ? 1 : -1;
    if (count <= 0) matched_readers_.erase(guid.guidPrefix);
    woken_ = true;
  }
  cv_.notify_one();
  logger_.debug("reply writer: {} client reader(s) matched", status.current_count);
}

std::optional<QueuedRequest> RequestIntake::next(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, timeout, [this] { return !queue_.empty() || woken_; });
  woken_ = false;
  if (queue_.empty()) return std::nullopt;
  QueuedRequest front = std::move(queue_.front());
  queue_.pop_front();
  return front;
}

void RequestIntake::wake() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    woken_ = true;
  }
  cv_.notify_all();
}

bool RequestIntake::replyReaderMatched(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return matched_readers_.count(prefix) > 0;
}

}  // namespace duloc::map_service
