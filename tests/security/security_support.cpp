// The DDS-Security tests' helpers (see security_support.hpp).
#include "security_support.hpp"

#include <duloc/wire/gen/fleetPubSubTypes.h>

#include <chrono>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <stdexcept>

#include "duloc/common/run_command.hpp"
#include "duloc/wire/fleet_qos.hpp"
#include "duloc/wire/fleet_topic.hpp"
#include "duloc/wire/fleet_topics.hpp"
#include "duloc/wire/pose_conversions.hpp"

namespace duloc::security_testing {

namespace dds = eprosima::fastdds::dds;

std::string makeFleetSecurity(const std::filesystem::path& dir, const std::string& vehicles,
                              const std::vector<std::string>& extra) {
  std::vector<std::string> argv{
      "/bin/bash",  std::string(DULOC_SOURCE_DIR) + "/deploy/security/make-fleet-security.sh",
      "--out",      dir.string(),
      "--vehicles", vehicles};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const ProgramRun run = runProgram(argv);
  if (run.exit_code != 0) {
    throw std::runtime_error("make-fleet-security.sh failed (" + std::to_string(run.exit_code) +
                             "):\n" + run.output);
  }
  return run.output;
}

ProgramRun runProgram(const std::vector<std::string>& argv, double timeout_s) {
  process::CommandOptions options;
  options.merge_stderr = true;
  options.timeout_s = timeout_s;
  const auto result = process::runCommand(argv, options);
  return {result.exit_code, result.out};
}

wire::MapParticipantConfig participantConfig(int domain, const std::string& name,
                                             const wire::SecurityConfig& security) {
  wire::MapParticipantConfig config;
  config.domain_id = domain;
  config.name = name;
  config.security = security;
  return config;
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnon-virtual-dtor"
struct PoseCounter::Listener final : public dds::DataReaderListener {
  explicit Listener(PoseCounter& owner) : owner_(owner) {}
  void on_data_available(dds::DataReader* reader) override {
    msg::VehiclePose pose;
    dds::SampleInfo info;
    while (reader->take_next_sample(&pose, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(owner_.mutex_);
      ++owner_.counts_[pose.vehicle_id()];
    }
  }
  PoseCounter& owner_;
  using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
};
#pragma GCC diagnostic pop

PoseCounter::PoseCounter(int domain, const std::string& name, const wire::SecurityConfig& security)
    : listener_(std::make_unique<Listener>(*this)),
      participant_(participantConfig(domain, name, security)) {
  auto* p = participant_.participant();
  subscriber_ = p->create_subscriber(wire::anyVehicleSubscriberQos());
  if (subscriber_ == nullptr) throw std::runtime_error("pose counter: no subscriber");
  reader_ = subscriber_->create_datareader(
      wire::fleetTopic(p, wire::kVehiclePoseTopic, new msg::VehiclePosePubSubType()),
      wire::vehiclePoseReaderQos(), listener_.get());
  if (reader_ == nullptr) throw std::runtime_error("pose counter: no reader (not granted?)");
}

PoseCounter::~PoseCounter() {
  subscriber_->delete_datareader(reader_);
  participant_.participant()->delete_subscriber(subscriber_);
}

std::map<std::string, int> PoseCounter::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

int PoseCounter::total() const {
  int total = 0;
  for (const auto& [id, n] : counts()) total += n;
  return total;
}

msg::VehiclePose poseAt(const std::string& vehicle_id, std::uint64_t seq, double x_m, double y_m) {
  wire::PoseEstimate p;
  p.vehicle_id = vehicle_id;
  p.seq = seq;
  p.stamp = std::chrono::duration_cast<std::chrono::nanoseconds>(
                std::chrono::system_clock::now().time_since_epoch())
                .count();
  p.T_map_imu.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  p.covariance *= 1e-3;
  return wire::toVehiclePose(p);
}

}  // namespace duloc::security_testing
