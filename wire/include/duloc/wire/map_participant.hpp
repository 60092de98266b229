// One DDS participant of the map-tile service with its three topics, the registered types and
// the reply-routing filter, and the QoS of each endpoint (XML profile or built-in). Both the
// map server and the agent-side tile client build on it; it owns every entity it creates and
// deletes them (before the participant) in its destructor.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <optional>
#include <string>

#include "duloc/common/logger.hpp"
#include "duloc/wire/dds_qos.hpp"
#include "duloc/wire/dds_security.hpp"
#include "duloc/wire/dds_transport.hpp"
#include "duloc/wire/domain.hpp"
#include "duloc/wire/reply_filter.hpp"
#include "duloc/wire/writer_partitions.hpp"

namespace duloc::wire {

struct MapParticipantConfig {
  int domain_id = 0;               ///< DDS domain, 0..kMaxDomainId (domain.hpp)
  std::string name;                ///< participant name (e.g. "duloc-mapserver", "IGV07")
  std::string profiles_file;       ///< Fast DDS XML; empty or missing: built-in QoS (and a warning)
  BuiltinTransportParams builtin;  ///< used only without a profiles file
  SecurityConfig security;         ///< dir empty: no DDS-Security; identity empty: `name`
  /// Applied over the profile or the built-in QoS; empty: $DULOC_DDS_TRANSPORT (dds_transport.hpp).
  std::optional<DdsTransport> transport;
};

/// Throws std::invalid_argument naming the field for a domain outside 0..kMaxDomainId or an empty
/// name.
void validate(const MapParticipantConfig& config);

class MapParticipant {
 public:
  /// Throws std::runtime_error naming the DDS entity it failed to create, or the security file
  /// that is missing, expired or does not fit (dds_security.hpp).
  MapParticipant(const MapParticipantConfig& config, const Logger& logger = {});
  ~MapParticipant();
  MapParticipant(const MapParticipant&) = delete;
  MapParticipant& operator=(const MapParticipant&) = delete;

  /// The writer of `endpoint`'s topic with its QoS; `listener` must outlive this object.
  eprosima::fastdds::dds::DataWriter* createWriter(
      Endpoint endpoint, eprosima::fastdds::dds::DataWriterListener* listener = nullptr);
  /// The reader of `endpoint`'s topic (replies through the routing filter); see createWriter().
  eprosima::fastdds::dds::DataReader* createReader(
      Endpoint endpoint, eprosima::fastdds::dds::DataReaderListener* listener = nullptr);

  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  eprosima::fastrtps::rtps::GuidPrefix_t guidPrefix() const;
  /// The partitions of the remote writers this participant discovered.
  const WriterPartitions& writerPartitions() const { return writer_partitions_; }
  /// "deploy/fastdds/duloc_profiles.xml" or "built-in QoS".
  const std::string& qosSource() const { return qos_source_; }
  DdsTransport transport() const { return transport_; }

 private:
  eprosima::fastdds::dds::Topic* topicOf(Endpoint endpoint) const;

  BuiltinTransportParams builtin_;
  bool from_xml_ = false;
  DdsTransport transport_ = DdsTransport::kSharedMemoryAndUdp;
  std::string qos_source_;
  ReplyRoutingFilterFactory filter_factory_;
  WriterPartitions writer_partitions_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::Topic* manifest_topic_ = nullptr;
  eprosima::fastdds::dds::Topic* request_topic_ = nullptr;
  eprosima::fastdds::dds::Topic* reply_topic_ = nullptr;
  eprosima::fastdds::dds::ContentFilteredTopic* routed_reply_topic_ = nullptr;
  Logger logger_;
};

}  // namespace duloc::wire
