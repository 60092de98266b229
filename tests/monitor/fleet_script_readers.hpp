// What the scripted fleet reads back from the monitor: every FleetAlert with its arrival time,
// and the FleetStatus samples (count and the last one).
#pragma once

#include <duloc/wire/gen/fleet.h>

#include <cstdint>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "duloc/common/time.hpp"

namespace duloc::monitor::testing {

struct Received {
  std::string alert_id;
  bool active = false;
  StampNs raised_ns = 0;
  StampNs arrival_ns = 0;  ///< wall clock at this process
  double value = 0.0;
  std::string message;
};

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
class AlertRecorder final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  std::vector<Received> received() const;

 private:
  mutable std::mutex mutex_;
  std::vector<Received> received_;
};

class StatusRecorder final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  /// received, vehicles, vehicles_online, active_alerts, stale_tiles, monitor_id of the last.
  nlohmann::json summary() const;

 private:
  mutable std::mutex mutex_;
  std::uint64_t count_ = 0;
  msg::FleetStatus last_;
};
#pragma GCC diagnostic pop

/// Wall clock [ns since the Unix epoch].
StampNs wallNowNs();

}  // namespace duloc::monitor::testing
