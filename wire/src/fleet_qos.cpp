// Built-in QoS of the fleet topics, kept equal to the fleet profiles of
// deploy/fastdds/duloc_profiles.xml.
#include "duloc/wire/fleet_qos.hpp"

#include <stdexcept>
#include <string>

#include "duloc/wire/fleet_topics.hpp"

namespace duloc::wire {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

/// A lost sample is repaired within ~100 ms instead of the default 3 s
/// heartbeat, so a reliable 1 Hz health report is not delayed past the
/// monitor's 1 s offline limit.
void fastHeartbeats(dds::DataWriterQos &qos) {
  qos.reliable_writer_qos().times.heartbeatPeriod = Duration_t(0, 100'000'000u);
  qos.reliable_writer_qos().times.nackResponseDelay = Duration_t(0, 1'000'000u);
}

void keepLast(dds::ResourceLimitsQosPolicy &limits, dds::HistoryQosPolicy &history, int depth,
              int instances) {
  history.kind = dds::KEEP_LAST_HISTORY_QOS;
  history.depth = depth;
  limits.max_instances = instances;
  limits.max_samples_per_instance = depth;
  limits.max_samples = depth * instances;
  limits.allocated_samples = depth < 100 ? depth : 100;
}

dds::DataWriterQos writer(int depth, int instances, dds::DurabilityQosPolicyKind durability) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = durability;
  qos.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;
  qos.data_sharing().off();
  keepLast(qos.resource_limits(), qos.history(), depth, instances);
  fastHeartbeats(qos);
  return qos;
}

dds::DataReaderQos reader(int depth, int instances, dds::DurabilityQosPolicyKind durability,
                          dds::ReliabilityQosPolicyKind reliability) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = reliability;
  qos.durability().kind = durability;
  qos.data_sharing().off();
  keepLast(qos.resource_limits(), qos.history(), depth, instances);
  return qos;
}

constexpr int kPoseDepth = 4;
constexpr int kOdomDepth = 10;  // rmw's default history depth

}  // namespace

const char *profileName(FleetEndpoint endpoint) {
  switch (endpoint) {
    case FleetEndpoint::kPoseWriter:
      return profile::kPoseWriter;
    case FleetEndpoint::kPoseReader:
      return profile::kPoseReader;
    case FleetEndpoint::kHealthWriter:
      return profile::kHealthWriter;
    case FleetEndpoint::kHealthReader:
      return profile::kHealthReader;
    case FleetEndpoint::kAlertWriter:
      return profile::kAlertWriter;
    case FleetEndpoint::kAlertReader:
      return profile::kAlertReader;
    case FleetEndpoint::kStatusWriter:
      return profile::kStatusWriter;
    case FleetEndpoint::kStatusReader:
      return profile::kStatusReader;
    case FleetEndpoint::kOdomWriter:
      return profile::kOdomWriter;
    case FleetEndpoint::kOdomReader:
      return profile::kOdomReader;
  }
  return "";
}

bool isWriter(FleetEndpoint endpoint) {
  switch (endpoint) {
    case FleetEndpoint::kPoseWriter:
    case FleetEndpoint::kHealthWriter:
    case FleetEndpoint::kAlertWriter:
    case FleetEndpoint::kStatusWriter:
    case FleetEndpoint::kOdomWriter:
      return true;
    default:
      return false;
  }
}

dds::DataWriterQos vehiclePoseWriterQos() {
  return writer(kPoseDepth, kMaxVehicles, dds::VOLATILE_DURABILITY_QOS);
}

dds::DataReaderQos vehiclePoseReaderQos(bool best_effort) {
  return reader(kPoseDepth, kMaxVehicles, dds::VOLATILE_DURABILITY_QOS,
                best_effort ? dds::BEST_EFFORT_RELIABILITY_QOS : dds::RELIABLE_RELIABILITY_QOS);
}

dds::DataWriterQos vehicleHealthWriterQos() {
  return writer(1, kMaxVehicles, dds::TRANSIENT_LOCAL_DURABILITY_QOS);
}

dds::DataReaderQos vehicleHealthReaderQos() {
  return reader(1, kMaxVehicles, dds::TRANSIENT_LOCAL_DURABILITY_QOS,
                dds::RELIABLE_RELIABILITY_QOS);
}

dds::DataWriterQos alertWriterQos() {
  return writer(1, kMaxAlerts, dds::TRANSIENT_LOCAL_DURABILITY_QOS);
}

dds::DataReaderQos alertReaderQos() {
  return reader(1, kMaxAlerts, dds::TRANSIENT_LOCAL_DURABILITY_QOS, dds::RELIABLE_RELIABILITY_QOS);
}

dds::DataWriterQos statusWriterQos() { return writer(1, 1, dds::VOLATILE_DURABILITY_QOS); }

dds::DataReaderQos statusReaderQos() {
  return reader(1, 1, dds::VOLATILE_DURABILITY_QOS, dds::RELIABLE_RELIABILITY_QOS);
}

dds::DataWriterQos odomWriterQos() { return writer(kOdomDepth, 1, dds::VOLATILE_DURABILITY_QOS); }

dds::DataReaderQos odomReaderQos() {
  return reader(kOdomDepth, 1, dds::VOLATILE_DURABILITY_QOS, dds::RELIABLE_RELIABILITY_QOS);
}

dds::DataWriterQos builtinWriterQos(FleetEndpoint endpoint) {
  switch (endpoint) {
    case FleetEndpoint::kPoseWriter:
      return vehiclePoseWriterQos();
    case FleetEndpoint::kHealthWriter:
      return vehicleHealthWriterQos();
    case FleetEndpoint::kAlertWriter:
      return alertWriterQos();
    case FleetEndpoint::kStatusWriter:
      return statusWriterQos();
    case FleetEndpoint::kOdomWriter:
      return odomWriterQos();
    default:
      throw std::invalid_argument(std::string("fleet builtinWriterQos: not a writer: ") +
                                  profileName(endpoint));
  }
}

dds::DataReaderQos builtinReaderQos(FleetEndpoint endpoint) {
  switch (endpoint) {
    case FleetEndpoint::kPoseReader:
      return vehiclePoseReaderQos();
    case FleetEndpoint::kHealthReader:
      return vehicleHealthReaderQos();
    case FleetEndpoint::kAlertReader:
      return alertReaderQos();
    case FleetEndpoint::kStatusReader:
      return statusReaderQos();
    case FleetEndpoint::kOdomReader:
      return odomReaderQos();
    default:
      throw std::invalid_argument(std::string("fleet builtinReaderQos: not a reader: ") +
                                  profileName(endpoint));
  }
}

dds::DataWriterQos writerQos(FleetEndpoint endpoint, const dds::Publisher &publisher,
                             bool *from_xml) {
  dds::DataWriterQos qos = builtinWriterQos(endpoint);
  const bool xml = publisher.get_datawriter_qos_from_profile(profileName(endpoint), qos) ==
                   ReturnCode_t::RETCODE_OK;
  if (!xml) qos = builtinWriterQos(endpoint);
  if (from_xml != nullptr) *from_xml = xml;
  return qos;
}

dds::DataReaderQos readerQos(FleetEndpoint endpoint, const dds::Subscriber &subscriber,
                             bool *from_xml) {
  dds::DataReaderQos qos = builtinReaderQos(endpoint);
  const bool xml = subscriber.get_datareader_qos_from_profile(profileName(endpoint), qos) ==
                   ReturnCode_t::RETCODE_OK;
  if (!xml) qos = builtinReaderQos(endpoint);
  if (from_xml != nullptr) *from_xml = xml;
  return qos;
}

}  // namespace duloc::wire
