// The scripted fleet's readers (see fleet_script_readers.hpp).
#include "fleet_script_readers.hpp"

#include <chrono>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

namespace duloc::monitor::testing {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

StampNs wallNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void AlertRecorder::on_data_available(dds::DataReader* reader) {
  msg::FleetAlert sample;
  dds::SampleInfo info;
  while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    std::lock_guard<std::mutex> lock(mutex_);
    received_.push_back({sample.alert_id(), sample.active(), sample.raised_ns(), wallNowNs(),
                         sample.value(), sample.message()});
  }
}

std::vector<Received> AlertRecorder::received() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return received_;
}

void StatusRecorder::on_data_available(dds::DataReader* reader) {
  msg::FleetStatus sample;
  dds::SampleInfo info;
  while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    std::lock_guard<std::mutex> lock(mutex_);
    ++count_;
    last_ = sample;
  }
}

nlohmann::json StatusRecorder::summary() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {{"received", count_},
          {"vehicles", last_.vehicles().size()},
          {"vehicles_online", last_.vehicles_online()},
          {"active_alerts", last_.active_alerts()},
          {"stale_tiles", last_.stale_tiles()},
          {"monitor_id", last_.monitor_id()}};
}

}  // namespace duloc::monitor::testing
