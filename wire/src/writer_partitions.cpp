// Remote writers' partitions from discovery (see writer_partitions.hpp).
#include "duloc/wire/writer_partitions.hpp"

#include <algorithm>

namespace duloc::wire {

using eprosima::fastrtps::rtps::WriterDiscoveryInfo;

void WriterPartitions::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                              WriterDiscoveryInfo&& info) {
  const auto guid = info.info.guid();
  std::lock_guard<std::mutex> lock(mutex_);
  switch (info.status) {
    case WriterDiscoveryInfo::DISCOVERED_WRITER:
    case WriterDiscoveryInfo::CHANGED_QOS_WRITER:
      partitions_[guid] = info.info.m_qos.m_partition.getNames();
      break;
    case WriterDiscoveryInfo::REMOVED_WRITER:
      partitions_.erase(guid);
      break;
  }
}

bool WriterPartitions::writesIn(const eprosima::fastrtps::rtps::GUID_t& writer,
                                const std::string& partition) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = partitions_.find(writer);
  if (it == partitions_.end()) return false;
  return std::find(it->second.begin(), it->second.end(), partition) != it->second.end();
}

}  // namespace duloc::wire
