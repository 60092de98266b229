// A participant of the test's own that reads the fleet topics of one vehicle (VehiclePose,
// VehicleHealth, rt/ odometry) with the fleet QoS and keeps every sample for the assertions.
#pragma once

#include <duloc/wire/gen/fleet.h>
#include <duloc/wire/gen/ros2_msgs.h>

#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <mutex>
#include <string>
#include <vector>

namespace duloc::wire::testing {

class FleetTestReader {
 public:
  FleetTestReader(int domain, const std::string& vehicle_id);
  ~FleetTestReader();
  FleetTestReader(const FleetTestReader&) = delete;
  FleetTestReader& operator=(const FleetTestReader&) = delete;

  std::vector<msg::VehiclePose> poses() const;
  std::vector<msg::VehicleHealth> health() const;
  std::vector<nav_msgs::msg::Odometry> odometry() const;
  /// Waits until at least `n` poses arrived; false on timeout.
  bool waitForPoses(std::size_t n, std::chrono::milliseconds timeout) const;

 private:
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
  class Listener final : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(FleetTestReader& owner) : owner_(owner) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

   private:
    FleetTestReader& owner_;
  };
#pragma GCC diagnostic pop

  mutable std::mutex mutex_;
  std::vector<msg::VehiclePose> poses_;
  std::vector<msg::VehicleHealth> health_;
  std::vector<nav_msgs::msg::Odometry> odometry_;
  std::string odom_topic_;
  Listener listener_{*this};
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
};

}  // namespace duloc::wire::testing
