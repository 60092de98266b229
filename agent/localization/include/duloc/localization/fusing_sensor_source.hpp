// A SensorSource whose LiDAR heads' own sweeps come out fused (HeadFusion): wraps any source
// (bag, simulator, DDS) so that the estimator sees one sweep per revolution in `lidar`.
#pragma once

#include <deque>
#include <memory>

#include "duloc/common/sensor_data.hpp"
#include "duloc/common/vehicle_calibration.hpp"
#include "duloc/core/head_fusion.hpp"

namespace duloc::localization {

class FusingSensorSource final : public SensorSource {
 public:
  /// `inner` must outlive this source. Throws std::invalid_argument as HeadFusion does.
  FusingSensorSource(SensorSource& inner, const VehicleCalibration& calibration,
                     core::HeadFusionParams params = {});

  /// Frames of `inner` in their order, head sweeps replaced by the fused sweeps they complete.
  /// Throws std::invalid_argument naming the frame of a sweep from no known head.
  std::optional<SensorFrame> next() override;

  const core::HeadFusion& fusion() const { return fusion_; }

 private:
  SensorSource& inner_;
  core::HeadFusion fusion_;
  std::deque<LidarSweep> ready_;
  bool inner_done_ = false;
};

}  // namespace duloc::localization
