// FusingSensorSource: head sweeps into HeadFusion, everything else straight through.
#include "duloc/localization/fusing_sensor_source.hpp"

#include <utility>

namespace duloc::localization {

FusingSensorSource::FusingSensorSource(SensorSource& inner, const VehicleCalibration& calibration,
                                       core::HeadFusionParams params)
    : inner_(inner), fusion_(calibration, std::move(params)) {}

std::optional<SensorFrame> FusingSensorSource::next() {
  while (true) {
    if (!ready_.empty()) {
      SensorFrame frame(std::move(ready_.front()));
      ready_.pop_front();
      return frame;
    }
    if (inner_done_) return std::nullopt;
    std::optional<SensorFrame> frame = inner_.next();
    if (!frame) {
      inner_done_ = true;
      for (LidarSweep& sweep : fusion_.flush()) ready_.push_back(std::move(sweep));
      continue;
    }
    auto* sweep = std::get_if<LidarSweep>(&*frame);
    if (sweep == nullptr) return frame;
    for (LidarSweep& fused : fusion_.add(std::move(*sweep))) ready_.push_back(std::move(fused));
  }
}

}  // namespace duloc::localization
