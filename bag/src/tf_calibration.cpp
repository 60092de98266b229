// calibrationFromTfStatic: head and IMU mounts from the transforms of the base frame.
#include "duloc/bag/tf_calibration.hpp"

#include <string>

namespace duloc::bag {

VehicleCalibration calibrationFromTfStatic(const std::vector<StampedTransform>& transforms,
                                           VehicleCalibration defaults) {
  static const std::string kHeadPrefix = "lidar_";
  VehicleCalibration calibration = std::move(defaults);
  calibration.heads.clear();
  for (const StampedTransform& transform : transforms) {
    if (transform.parent_frame != calibration.base_frame) continue;
    const std::string& child = transform.child_frame;
    if (child == calibration.imu.frame_id) {
      calibration.imu.T_base_imu = transform.T_parent_child;
    } else if (child.size() > kHeadPrefix.size() &&
               child.compare(0, kHeadPrefix.size(), kHeadPrefix) == 0 &&
               calibration.headByFrame(child) == nullptr) {
      LidarHeadCalibration head;
      head.name = child.substr(kHeadPrefix.size());
      head.frame_id = child;
      head.topic = "/lidar/" + head.name + "/points";
      head.T_base_head = transform.T_parent_child;
      calibration.heads.push_back(std::move(head));
    }
  }
  return calibration;
}

}  // namespace duloc::bag
