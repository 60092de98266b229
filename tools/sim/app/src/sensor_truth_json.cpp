// Drawn sensor errors as JSON (see the header for the layout).
#include "sensor_truth_json.hpp"

#include <string>

#include "duloc/sim/true_rig.hpp"
#include "duloc/sim/world/lidar_simulator.hpp"

namespace duloc::sim {
namespace {

nlohmann::json vectorJson(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

nlohmann::json mountJson(const Eigen::Isometry3d& T_nominal, const Eigen::Isometry3d& T_true) {
  const Eigen::Quaterniond q(T_true.rotation());
  const MountError error = mountError(T_nominal, T_true);
  return {{"t_m", vectorJson(T_true.translation())},
          {"q_xyzw", nlohmann::json::array({q.x(), q.y(), q.z(), q.w()})},
          {"error_rotation_vector_rad", vectorJson(error.dtheta)},
          {"error_translation_m", vectorJson(error.dp)}};
}

nlohmann::json triadJson(const ImuTriadErrors& triad, const char* bias_key) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) {
    rows.push_back(
        nlohmann::json::array({triad.scale_misalignment(r, 0), triad.scale_misalignment(r, 1),
                               triad.scale_misalignment(r, 2)}));
  }
  return {{"scale_misalignment", rows}, {bias_key, vectorJson(triad.turn_on_bias)}};
}

nlohmann::json lasersJson(const HeadLaserCalibration& lasers) {
  nlohmann::json out = nlohmann::json::array();
  for (int laser = 0; laser < vlp16::kLasers; ++laser) {
    const LaserCalibration& c = lasers[static_cast<std::size_t>(laser)];
    out.push_back({{"laser", laser},
                   {"ring", vlp16::ringOf(laser)},
                   {"elevation_offset_rad", c.elevation_offset_rad},
                   {"azimuth_offset_rad", c.azimuth_offset_rad},
                   {"range_offset_m", c.range_offset_m}});
  }
  return out;
}

}  // namespace

nlohmann::json sensorTruthJson(const VehicleSensorTruth& truth, const VehicleRig& nominal,
                               const RealismSources& realism) {
  nlohmann::json heads = nlohmann::json::array();
  for (std::size_t h = 0; h < truth.rig.heads.size(); ++h) {
    nlohmann::json head = {
        {"frame_id", kHeadFrames[h]},
        {"T_lidar_head", mountJson(nominal.heads[h].T_lidar_head, truth.rig.heads[h].T_lidar_head)},
        {"clock_offset_s", truth.clocks.heads[h].offset_s},
        {"clock_drift_ppm", truth.clocks.heads[h].drift * 1e6}};
    if (truth.lasers) head["lasers"] = lasersJson((*truth.lasers)[h]);
    heads.push_back(head);
  }
  nlohmann::json json = {{"realism", realism.names()},
                         {"T_lidar_imu", mountJson(nominal.T_lidar_imu, truth.rig.T_lidar_imu)},
                         {"imu_stamp_jitter_s", truth.clocks.imu_jitter_sigma_s},
                         {"heads", heads}};
  if (truth.imu) {
    json["imu"] = {{"model", "ADIS16470 class"},
                   {"gyro", triadJson(truth.imu->gyro, "turn_on_bias_rad_s")},
                   {"accel", triadJson(truth.imu->accel, "turn_on_bias_m_s2")}};
  }
  return json;
}

}  // namespace duloc::sim
