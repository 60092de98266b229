// Simulator frames in arrival order: the initial pose, then per period the IMU samples (and ground
// truth) by arrival time, then each head's sweep when it completes.
#include "duloc/sim/sim_sensor_source.hpp"

#include <algorithm>
#include <stdexcept>

namespace duloc::sim {

SimSensorSource::SimSensorSource(std::shared_ptr<FleetSimulation> simulation, int vehicle,
                                 bool with_ground_truth)
    : simulation_(std::move(simulation)), vehicle_(vehicle), with_ground_truth_(with_ground_truth) {
  if (!simulation_) throw std::invalid_argument("SimSensorSource needs a simulation");
  if (vehicle < 0 || vehicle >= simulation_->vehicleCount()) {
    throw std::out_of_range("SimSensorSource: no vehicle with index " + std::to_string(vehicle));
  }
}

// GCC 12 at -O3 reports moving a std::variant of these aggregates into std::optional as "maybe
// uninitialized" (a known false positive of its variant analysis); every member has an initializer.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
std::optional<SensorFrame> SimSensorSource::next() {
  if (!started_) {
    started_ = true;
    pending_.emplace_back(simulation_->initialPose(vehicle_));
  }
  while (pending_.empty() && !finished_) fillNextPeriod();
  if (pending_.empty()) return std::nullopt;
  std::optional<SensorFrame> frame(std::in_place, std::move(pending_.front()));
  pending_.pop_front();
  return frame;
}
#pragma GCC diagnostic pop

void SimSensorSource::fillNextPeriod() {
  std::vector<VehiclePeriod> periods = simulation_->simulatePeriod({vehicle_});
  VehiclePeriod& period = periods.front();
  std::size_t g = 0;
  for (std::size_t i = 0; i < period.imu.size(); ++i) {
    while (with_ground_truth_ && g < period.ground_truth.size() &&
           period.ground_truth[g].pose.stamp < period.imu_arrival[i]) {
      pending_.emplace_back(period.ground_truth[g++]);
    }
    pending_.emplace_back(period.imu[i]);
  }
  while (with_ground_truth_ && g < period.ground_truth.size())
    pending_.emplace_back(period.ground_truth[g++]);
  // Each head's sweep as its driver publishes it (own frame and clock), the earlier end first: the
  // agent fuses them with the calibration it was given, as on a real vehicle.
  for (const std::size_t h : period.headsInArrivalOrder()) {
    LidarSweep& sweep = period.head_sweeps[h];
    sweep.object_ids.clear();
    pending_.emplace_back(std::move(sweep));
  }
  finished_ = !simulation_->advance();
}

}  // namespace duloc::sim
