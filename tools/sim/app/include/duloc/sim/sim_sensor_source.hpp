// A SensorSource fed straight from the simulator, no bag in between: the agent can localize one
// fleet vehicle live while the simulation runs. Ground truth is left out unless asked for.
#pragma once

#include <deque>
#include <memory>

#include "duloc/common/sensor_data.hpp"
#include "duloc/sim/fleet_simulation.hpp"

namespace duloc::sim {

class SimSensorSource : public SensorSource {
 public:
  /// Streams vehicle `vehicle` (index from 0) of `simulation`, which it advances; the simulation
  /// must not be stepped by anyone else meanwhile.
  SimSensorSource(std::shared_ptr<FleetSimulation> simulation, int vehicle,
                  bool with_ground_truth = false);

  std::optional<SensorFrame> next() override;

 private:
  void fillNextPeriod();

  std::shared_ptr<FleetSimulation> simulation_;
  int vehicle_ = 0;
  bool with_ground_truth_ = false;
  bool finished_ = false;
  bool started_ = false;
  std::deque<SensorFrame> pending_;
};

}  // namespace duloc::sim
