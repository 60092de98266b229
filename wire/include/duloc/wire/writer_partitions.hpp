// The partitions of every remote writer a participant discovered, so that a reader can tell in
// which partition a sample was written. Access control (Fast DDS 2.9) enforces topic names and
// partitions, never keys: a vehicle may write its pose only in its own partition, and a reader
// that takes a sample whose vehicle id is not its writer's partition has a forgery in hand.
#pragma once

#include <fastdds/rtps/common/Guid.h>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace duloc::wire {

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
class WriterPartitions final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

  /// True when `writer` was discovered (and not removed since) with `partition` among its
  /// partitions. A writer not yet seen (its sample overtook the discovery callback) is false.
  bool writesIn(const eprosima::fastrtps::rtps::GUID_t& writer, const std::string& partition) const;

 private:
  mutable std::mutex mutex_;
  std::map<eprosima::fastrtps::rtps::GUID_t, std::vector<std::string>> partitions_;
};
#pragma GCC diagnostic pop

}  // namespace duloc::wire
