// Shared by the DDS-Security tests: fleet material made by the real script, and in-process
// participants of the test's own (secured or not) that count what they receive or publish a
// vehicle's pose.
#pragma once

#include <duloc/wire/gen/fleet.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "duloc/wire/dds_security.hpp"
#include "duloc/wire/map_participant.hpp"
#include "duloc/wire/vehicle_publisher.hpp"

namespace duloc::security_testing {

/// Runs deploy/security/make-fleet-security.sh --out `dir` --vehicles `vehicles` `extra`;
/// returns its stdout and stderr, throws std::runtime_error with them when it fails.
std::string makeFleetSecurity(const std::filesystem::path& dir, const std::string& vehicles,
                              const std::vector<std::string>& extra = {});

/// Runs `argv` to its end; returns the exit code and the merged output.
struct ProgramRun {
  int exit_code = -1;
  std::string output;
};
ProgramRun runProgram(const std::vector<std::string>& argv, double timeout_s = 60.0);

/// A participant on `domain` with `security` (dir empty: none), named `name`.
wire::MapParticipantConfig participantConfig(int domain, const std::string& name,
                                             const wire::SecurityConfig& security);

/// Counts the VehiclePose samples it receives per vehicle id, from every partition.
class PoseCounter {
 public:
  PoseCounter(int domain, const std::string& name, const wire::SecurityConfig& security);
  ~PoseCounter();
  PoseCounter(const PoseCounter&) = delete;
  PoseCounter& operator=(const PoseCounter&) = delete;

  std::map<std::string, int> counts() const;
  int total() const;

 private:
  struct Listener;
  mutable std::mutex mutex_;
  std::map<std::string, int> counts_;
  std::unique_ptr<Listener> listener_;
  wire::MapParticipant participant_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

/// Pose number `seq` of `vehicle_id` at (x, y) [m], stamped now.
msg::VehiclePose poseAt(const std::string& vehicle_id, std::uint64_t seq, double x_m, double y_m);

}  // namespace duloc::security_testing
