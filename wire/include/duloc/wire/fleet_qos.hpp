// QoS of the fleet topics (fleet_topics.hpp): built-in values, overridable per
// endpoint by a profile of the same name in a loaded Fast DDS XML file
// (deploy/fastdds/duloc_profiles.xml). Why these values: pose and odometry are
// streams where only the newest sample matters (short KEEP_LAST, VOLATILE: a
// late joiner waits 50 ms for the next one); health and alerts are state
// (TRANSIENT_LOCAL, one sample per key), so a monitor that starts late sees
// every vehicle's last report and every active alert at once. Keyed topics
// allow up to kMaxVehicles / kMaxAlerts instances (the Fast DDS default of 10
// instances would drop vehicles of a 32-vehicle fleet).
#pragma once

#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>

namespace duloc::wire {

/// Instances a keyed fleet endpoint holds: vehicles (pose, health) and alerts.
constexpr int kMaxVehicles = 256;
constexpr int kMaxAlerts = 4096;

/// [s] lease of the liveliness the vehicles' pose and health writers offer (MANUAL_BY_TOPIC):
/// asserted by each sample and by the agent's heartbeat apart from its estimator
/// (liveliness_heartbeat.hpp), so a reader that requests it tells a busy vehicle from a dead one
/// within a lease.
constexpr double kVehicleLeaseS = 1.0;

/// Each topic's writer, then its reader (the built-in QoS are tables in this order).
enum class FleetEndpoint {
  kPoseWriter,
  kPoseReader,
  kHealthWriter,
  kHealthReader,
  kAlertWriter,
  kAlertReader,
  kStatusWriter,
  kStatusReader,
  kOdomWriter,
  kOdomReader,
};

/// XML profile name of an endpoint (topics.hpp, namespace profile).
const char *profileName(FleetEndpoint endpoint);
bool isWriter(FleetEndpoint endpoint);

/// Built-in QoS per topic.
eprosima::fastdds::dds::DataWriterQos vehiclePoseWriterQos();
/// `best_effort`: a display that wants only the newest pose and never repairs
/// lost samples.
eprosima::fastdds::dds::DataReaderQos vehiclePoseReaderQos(bool best_effort = false);
eprosima::fastdds::dds::DataWriterQos vehicleHealthWriterQos();
eprosima::fastdds::dds::DataReaderQos vehicleHealthReaderQos();
/// The monitor's reader of the vehicles' liveliness on the health topic: the health reader's QoS,
/// VOLATILE, requesting MANUAL_BY_TOPIC liveliness with `lease_s` (>= kVehicleLeaseS to match the
/// vehicles' writers). Fast DDS 2.9 tells only a reader that requests a finite lease of its
/// writers' liveliness, judges every writer by the kind and lease that reader requests, and for
/// the AUTOMATIC kind counts one writer's assertion for all (one live vehicle kept a stopped one
/// alive): MANUAL_BY_TOPIC judges each writer by its own. A writer offering a weaker kind, or a
/// longer lease, does not match such a reader, so the monitor reads the samples with the plain
/// health reader and keeps this one for liveliness only.
eprosima::fastdds::dds::DataReaderQos vehicleLivelinessReaderQos(double lease_s = kVehicleLeaseS);
eprosima::fastdds::dds::DataWriterQos alertWriterQos();
eprosima::fastdds::dds::DataReaderQos alertReaderQos();
eprosima::fastdds::dds::DataWriterQos statusWriterQos();
eprosima::fastdds::dds::DataReaderQos statusReaderQos();
eprosima::fastdds::dds::DataWriterQos odomWriterQos();
eprosima::fastdds::dds::DataReaderQos odomReaderQos();

/// Built-in QoS of `endpoint`; throws std::invalid_argument for a reader passed
/// to builtinWriterQos (and the reverse).
eprosima::fastdds::dds::DataWriterQos builtinWriterQos(FleetEndpoint endpoint);
eprosima::fastdds::dds::DataReaderQos builtinReaderQos(FleetEndpoint endpoint);

/// The publisher of one vehicle's pose and health: in the partition vehiclePartition(id).
eprosima::fastdds::dds::PublisherQos vehiclePublisherQos(const std::string &vehicle_id);
/// A subscriber that reads the pose and health of every vehicle (kAnyVehiclePartition).
eprosima::fastdds::dds::SubscriberQos anyVehicleSubscriberQos();

/// The QoS of `endpoint`: its XML profile when `publisher` (subscriber) finds
/// one in the loaded profiles, else the built-in value. `from_xml` tells which
/// one was used (may be null).
eprosima::fastdds::dds::DataWriterQos writerQos(FleetEndpoint endpoint,
                                                const eprosima::fastdds::dds::Publisher &publisher,
                                                bool *from_xml = nullptr);
eprosima::fastdds::dds::DataReaderQos readerQos(
    FleetEndpoint endpoint, const eprosima::fastdds::dds::Subscriber &subscriber,
    bool *from_xml = nullptr);

}  // namespace duloc::wire
