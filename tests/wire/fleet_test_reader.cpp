// The test's fleet reader (see fleet_test_reader.hpp).
#include "fleet_test_reader.hpp"

#include <duloc/wire/gen/fleetPubSubTypes.h>
#include <duloc/wire/gen/ros2_msgsPubSubTypes.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <stdexcept>
#include <thread>

#include "duloc/wire/dds_qos.hpp"
#include "duloc/wire/fleet_qos.hpp"
#include "duloc/wire/fleet_topic.hpp"
#include "duloc/wire/fleet_topics.hpp"

namespace duloc::wire::testing {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

template <typename T>
void takeAll(dds::DataReader* reader, std::vector<T>& out) {
  T sample;
  dds::SampleInfo info;
  while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) out.push_back(sample);
  }
}

}  // namespace

void FleetTestReader::Listener::on_data_available(dds::DataReader* reader) {
  std::lock_guard<std::mutex> lock(owner_.mutex_);
  const std::string topic = reader->get_topicdescription()->get_name();
  if (topic == kVehiclePoseTopic) {
    takeAll(reader, owner_.poses_);
  } else if (topic == kVehicleHealthTopic) {
    takeAll(reader, owner_.health_);
  } else {
    takeAll(reader, owner_.odometry_);
  }
}

FleetTestReader::FleetTestReader(int domain, const std::string& vehicle_id)
    : odom_topic_(odomTopic(vehicle_id)) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  participant_ =
      factory->create_participant(domain, wire::builtinParticipantQos("fleet-test-reader"));
  if (participant_ == nullptr) throw std::runtime_error("test reader: no participant");
  // Pose and health in every vehicle's partition; the odometry in the default one, which "*"
  // does not match.
  dds::Subscriber* vehicles = participant_->create_subscriber(wire::anyVehicleSubscriberQos());
  dds::Subscriber* odometry = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  auto reader = [&](dds::Subscriber* subscriber, dds::Topic* topic, const dds::DataReaderQos& qos) {
    if (subscriber->create_datareader(topic, qos, &listener_) == nullptr) {
      throw std::runtime_error("test reader: no reader on " + topic->get_name());
    }
  };
  reader(vehicles, fleetTopic(participant_, kVehiclePoseTopic, new msg::VehiclePosePubSubType()),
         vehiclePoseReaderQos());
  reader(vehicles,
         fleetTopic(participant_, kVehicleHealthTopic, new msg::VehicleHealthPubSubType()),
         vehicleHealthReaderQos());
  reader(odometry, fleetTopic(participant_, odom_topic_, new nav_msgs::msg::OdometryPubSubType()),
         odomReaderQos());
}

FleetTestReader::~FleetTestReader() {
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

std::vector<msg::VehiclePose> FleetTestReader::poses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return poses_;
}

std::vector<msg::VehicleHealth> FleetTestReader::health() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return health_;
}

std::vector<nav_msgs::msg::Odometry> FleetTestReader::odometry() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return odometry_;
}

bool FleetTestReader::waitForPoses(std::size_t n, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (poses_.size() >= n) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace duloc::wire::testing
