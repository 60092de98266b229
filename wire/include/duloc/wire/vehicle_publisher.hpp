// The writers of one vehicle on the fleet topics: VehiclePose, VehicleHealth (both offering
// MANUAL_BY_TOPIC liveliness, fleet_qos.hpp) and the ROS 2 odometry on rt/duloc/<vehicle_id>/odom,
// on a participant the caller owns (the agent shares its map-service participant). Pose and health
// are written in the vehicle's partition (vehiclePartition()), the odometry in the default
// partition. Deletes its entities, never the participant, in its destructor.
#pragma once

#include <duloc/wire/gen/fleet.h>
#include <duloc/wire/gen/ros2_msgs.h>

#include <atomic>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <string>

#include "duloc/common/logger.hpp"
#include "duloc/wire/fleet_qos.hpp"

namespace duloc::wire {

struct VehiclePublisherConfig {
  std::string vehicle_id;  ///< "IGV07": the key of every sample and part of the odometry topic
  bool odometry = true;    ///< also publish rt/duloc/<vehicle_id>/odom
};

/// Throws std::invalid_argument for an empty vehicle id or one a topic name cannot hold.
void validate(const VehiclePublisherConfig& config);

class VehiclePublisher {
 public:
  /// `participant` must outlive this object. Throws std::runtime_error naming the DDS entity it
  /// failed to create.
  VehiclePublisher(eprosima::fastdds::dds::DomainParticipant* participant,
                   const VehiclePublisherConfig& config, const Logger& logger = {});
  ~VehiclePublisher();
  VehiclePublisher(const VehiclePublisher&) = delete;
  VehiclePublisher& operator=(const VehiclePublisher&) = delete;

  /// false when the write failed (logged at debug level; the caller counts it).
  bool publish(msg::VehiclePose& pose);
  bool publish(msg::VehicleHealth& health);
  bool publish(nav_msgs::msg::Odometry& odometry);
  /// Asserts the pose and health writers' liveliness without a sample (thread-safe beside
  /// publish()); false when DDS refused it.
  bool assertLiveliness();

  /// Readers currently matched per topic.
  int poseReaders() const { return listener_.pose_readers; }
  int healthReaders() const { return listener_.health_readers; }
  int odometryReaders() const { return listener_.odom_readers; }

 private:
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
  class Listener final : public eprosima::fastdds::dds::DataWriterListener {
   public:
    void on_publication_matched(
        eprosima::fastdds::dds::DataWriter* writer,
        const eprosima::fastdds::dds::PublicationMatchedStatus& status) override;
    std::atomic<int> pose_readers{0};
    std::atomic<int> health_readers{0};
    std::atomic<int> odom_readers{0};
  };
#pragma GCC diagnostic pop
  eprosima::fastdds::dds::DataWriter* createWriter(eprosima::fastdds::dds::Publisher* publisher,
                                                   eprosima::fastdds::dds::Topic* topic,
                                                   FleetEndpoint endpoint);
  void deletePublishers();

  VehiclePublisherConfig config_;
  Logger logger_;
  Listener listener_;
  eprosima::fastdds::dds::DomainParticipant* participant_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;       ///< pose, health: own partition
  eprosima::fastdds::dds::Publisher* odom_publisher_ = nullptr;  ///< default partition (ROS 2)
  eprosima::fastdds::dds::DataWriter* pose_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* health_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* odom_writer_ = nullptr;
};

}  // namespace duloc::wire
