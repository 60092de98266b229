// Input checks of pose and health reports (see report_check.hpp).
#include "duloc/monitor/report_check.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>

namespace duloc::monitor {

namespace {

template <std::size_t N>
bool allFinite(const std::array<double, N>& values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

std::string checkEnums(int state, int mode) {
  if (state < 0 || state >= kVehicleStateCount) return fmt::format("unknown state {}", state);
  if (mode < 0 || mode >= kLocalizationModeCount) return fmt::format("unknown mode {}", mode);
  return {};
}

}  // namespace

std::string checkVehicleId(const std::string& id) {
  if (id.empty()) return "empty vehicle id";
  if (id.size() > 64) return "vehicle id longer than 64 characters";
  for (char c : id) {
    if (!std::isprint(static_cast<unsigned char>(c)) || c == ' ') {
      return "vehicle id with non-printable characters";
    }
  }
  return {};
}

bool isConventionalId(const std::string& id) {
  return id.size() == 5 && id.compare(0, 3, "IGV") == 0 &&
         std::isdigit(static_cast<unsigned char>(id[3])) &&
         std::isdigit(static_cast<unsigned char>(id[4]));
}

std::string checkPose(const PoseReport& pose) {
  if (auto bad = checkVehicleId(pose.vehicle_id); !bad.empty()) return bad;
  if (!allFinite(pose.p_map_imu)) return "position not finite";
  if (!allFinite(pose.q_map_imu)) return "orientation not finite";
  if (!allFinite(pose.v_map)) return "velocity not finite";
  double norm2 = 0.0;
  for (double v : pose.q_map_imu) norm2 += v * v;
  if (std::abs(std::sqrt(norm2) - 1.0) > 0.01) return "orientation not a unit quaternion";
  return checkEnums(pose.state, pose.mode);
}

std::string checkHealth(const HealthReport& h) {
  if (auto bad = checkVehicleId(h.vehicle_id); !bad.empty()) return bad;
  const std::array<double, 9> values{
      h.prior_inlier_ratio, h.prior_residual_rms_m, h.position_sigma_m,
      h.map_check_offset_m, h.map_check_yaw_rad,    h.map_check_inlier_ratio,
      h.max_pose_jump_m,    h.imu_rate_hz,          h.lidar_rate_hz};
  if (!allFinite(values)) return "health metric not finite";
  if (h.imu_rate_hz < 0.0 || h.lidar_rate_hz < 0.0) return "negative sensor rate";
  if (h.map_check_offset_m < 0.0) return "negative map check offset";
  return checkEnums(h.state, h.mode);
}

}  // namespace duloc::monitor
