// Ray casting the synthetic survey head by head.
#include "synthetic_survey.hpp"

#include <cmath>

#include "synthetic_scene.hpp"

namespace duloc::mapbuild::testing {
namespace {

constexpr StampNs kStart = 1'000'000'000'000LL;

/// Container rows in the four quadrants around the lanes (x = 0 and y = 0), a tall wall and
/// a few single boxes, so every head sees walls facing many ways.
Scene yard() {
  Scene scene;
  std::uint32_t id = 1;
  for (const float sx : {-1.0F, 1.0F}) {
    for (const float sy : {-1.0F, 1.0F}) {
      scene.boxes.push_back({{sx * 10.0F - 6.0F, sy * 9.0F - 1.25F, 0.0F},
                             {sx * 10.0F + 6.0F, sy * 9.0F + 1.25F, 2.6F},
                             id++});
      scene.boxes.push_back({{sx * 24.0F - 1.25F, sy * 14.0F - 6.0F, 0.0F},
                             {sx * 24.0F + 1.25F, sy * 14.0F + 6.0F, 5.2F},
                             id++});
      scene.boxes.push_back({{sx * 14.0F - 1.0F, sy * 22.0F - 1.0F, 0.0F},
                             {sx * 14.0F + 1.0F, sy * 22.0F + 1.0F, 3.5F},
                             id++});
    }
  }
  scene.boxes.push_back({{-45.0F, 30.0F, 0.0F}, {45.0F, 31.0F, 8.0F}, id++});
  return scene;
}

Eigen::Isometry3d pose(double x, double y, double z, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

VehicleCalibration rig() {
  VehicleCalibration calibration;
  LidarHeadCalibration front;
  front.name = "front_left";
  front.frame_id = "lidar_front_left";
  front.topic = "/lidar/front_left/points";
  front.T_base_head = pose(7.2, 1.3, 1.05, M_PI / 4.0);
  LidarHeadCalibration rear = front;
  rear.name = "rear_right";
  rear.frame_id = "lidar_rear_right";
  rear.topic = "/lidar/rear_right/points";
  rear.T_base_head = pose(-7.2, -1.3, 1.05, -3.0 * M_PI / 4.0);
  calibration.heads = {front, rear};
  calibration.imu.T_base_imu = pose(0.6, -0.2, -0.35, 0.0);
  return calibration;
}

/// T_map_base along the four lanes, the body 0.85 m above the ground.
std::vector<Eigen::Isometry3d> lanePoses(double spacing_m) {
  std::vector<Eigen::Isometry3d> poses;
  const int steps = static_cast<int>(std::lround(60.0 / spacing_m));
  for (int i = 0; i <= steps; ++i) poses.push_back(pose(-30.0 + spacing_m * i, -1.5, 0.85, 0.0));
  for (int i = 0; i <= steps; ++i) poses.push_back(pose(30.0 - spacing_m * i, 1.5, 0.85, M_PI));
  for (int i = 0; i <= steps / 2; ++i)
    poses.push_back(pose(1.5, -15.0 + spacing_m * i, 0.85, M_PI / 2.0));
  for (int i = 0; i <= steps / 2; ++i)
    poses.push_back(pose(-1.5, 15.0 - spacing_m * i, 0.85, -M_PI / 2.0));
  return poses;
}

}  // namespace

SyntheticSurvey makeSyntheticSurvey(const std::vector<MountCorrection>& errors,
                                    double sweep_spacing_m) {
  SyntheticSurvey survey;
  survey.nominal = rig();
  survey.errors = errors;
  const Scene scene = yard();
  ScanPattern pattern;
  pattern.azimuth_steps = 900;
  pattern.max_range = 60.0F;
  const std::vector<Eigen::Vector3f> directions = rayDirections(pattern);
  std::vector<StampedPose> ins;
  StampNs stamp = kStart;
  for (const Eigen::Isometry3d& T_map_base : lanePoses(sweep_spacing_m)) {
    LidarSweep sweep;
    sweep.stamp = stamp;
    for (std::size_t h = 0; h < survey.nominal.heads.size(); ++h) {
      const Eigen::Isometry3d& T_nominal = survey.nominal.heads[h].T_base_head;
      const Eigen::Isometry3f T_map_head =
          (T_map_base * errors[h].applyTo(T_nominal)).cast<float>();
      const Eigen::Isometry3f T_base_head_nominal = T_nominal.cast<float>();
      for (std::size_t k = 0; k < directions.size(); ++k) {
        std::uint32_t id = 0;
        const float range = castRay(scene, T_map_head.translation(),
                                    T_map_head.linear() * directions[k], pattern.max_range, &id);
        if (id == 0xffffffffU) continue;
        const Eigen::Vector3f p_base = T_base_head_nominal * (range * directions[k]);
        LidarPoint point;
        point.x = p_base.x();
        point.y = p_base.y();
        point.z = p_base.z();
        point.ring = static_cast<std::uint16_t>(16 * h + k % pattern.elevations_deg.size());
        sweep.points.push_back(point);
      }
    }
    survey.sweeps.push_back(std::move(sweep));
    ins.push_back(StampedPose::fromTransform(stamp, T_map_base * survey.nominal.imu.T_base_imu));
    stamp += 1'000'000'000LL;
  }
  survey.T_map_imu = Trajectory(std::move(ins));
  return survey;
}

}  // namespace duloc::mapbuild::testing
