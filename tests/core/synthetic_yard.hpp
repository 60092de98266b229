// A small synthetic scenario for tests that run the whole estimator without the simulator: a
// 41 m x 41 m yard (ground, four 4 m walls, one container) as prior-map planes on 1 m voxels, and a
// vehicle standing in it at a known pose, seen by a 10 Hz LiDAR (points on the surfaces with
// 1 cm noise) and a 100 Hz IMU, after a start pose on the stream.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "duloc/common/sensor_data.hpp"
#include "duloc/core/estimator_params.hpp"
#include "duloc/core/prior_map.hpp"

namespace duloc::core::testing {

class SyntheticYard : public SensorSource {
 public:
  /// `seconds` [s] of frames; the first sweep ends after 1 s of IMU (the static alignment's).
  explicit SyntheticYard(double seconds) : end_(fromSeconds(seconds)) {
    T_map_imu_ =
        Eigen::Translation3d(2.0, -3.0, 1.7) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 6000; ++n) surface_.push_back(surfacePoint(n, u(rng), u(rng), u(rng)));
  }

  /// The true T_map_imu of the standing vehicle.
  const Eigen::Isometry3d& truePose() const { return T_map_imu_; }

  /// The yard's planes as the tiler makes them (centroids on voxel centres), moved by `shift_map`.
  static PriorMap priorMap(const Eigen::Vector3f& shift_map = Eigen::Vector3f::Zero()) {
    std::vector<PriorPlane> planes;
    auto add = [&planes, &shift_map](float x, float y, float z, const Eigen::Vector3f& normal) {
      PriorPlane plane;
      plane.centroid = Eigen::Vector3f(x, y, z) + shift_map;
      plane.normal = normal;
      plane.planarity = 0.9F;
      plane.point_count = 50;
      plane.thickness = 0.02F;
      planes.push_back(plane);
    };
    for (int i = -20; i <= 20; ++i) {
      const float c = static_cast<float>(i) + 0.5F;
      for (int j = -20; j <= 20; ++j)
        add(c, static_cast<float>(j) + 0.5F, 0.5F, Eigen::Vector3f::UnitZ());
      for (int z = 0; z < 4; ++z) {
        const float h = static_cast<float>(z) + 0.5F;
        add(20.5F, c, h, -Eigen::Vector3f::UnitX());
        add(-20.5F, c, h, Eigen::Vector3f::UnitX());
        add(c, 20.5F, h, -Eigen::Vector3f::UnitY());
        add(c, -20.5F, h, Eigen::Vector3f::UnitY());
      }
    }
    for (int k = 0; k < 4; ++k) {  // the container's west and south faces
      for (int z = 0; z < 3; ++z) {
        const float h = static_cast<float>(z) + 0.5F;
        add(6.5F, 8.5F + static_cast<float>(k), h, -Eigen::Vector3f::UnitX());
        add(6.5F + static_cast<float>(k), 8.5F, h, -Eigen::Vector3f::UnitY());
      }
    }
    PriorMap map;
    map.setTile(1, planes);
    return map;
  }

  /// The start pose, then IMU every 10 ms from 0 with a sweep every 100 ms after the IMU sample
  /// past its last point.
  std::optional<SensorFrame> next() override {
    if (!started_) {
      started_ = true;
      InitialPose start;
      start.pose = StampedPose::fromTransform(0, T_map_imu_);
      return SensorFrame(start);
    }
    if (sweep_due_) {
      sweep_due_ = false;
      return SensorFrame(sweep(sweep_stamp_));
    }
    if (imu_stamp_ > end_) return std::nullopt;
    ImuSample imu;
    imu.stamp = imu_stamp_;
    imu.linear_acceleration =
        T_map_imu_.rotation().transpose() * Eigen::Vector3d(0.0, 0.0, EstimatorParams{}.gravity);
    imu_stamp_ += kImuPeriod;
    // A sweep arrives once the IMU has passed its last point (99 ms after its stamp).
    if (imu.stamp >= sweep_stamp_ + kSweepSpan) sweep_due_ = true;
    return SensorFrame(imu);
  }

 private:
  static constexpr StampNs kImuPeriod = 10'000'000;
  static constexpr StampNs kSweepPeriod = 100'000'000;
  static constexpr StampNs kSweepSpan = 99'000'000;  ///< first to last point of a sweep

  /// Point n of the surfaces: ground, the four walls and the container in turn.
  static Eigen::Vector3d surfacePoint(int n, double a, double b, double c) {
    const double along = -20.4 + 40.8 * a;
    const double up = 0.5 + 3.0 * b;
    switch (n % 6) {
      case 0:
        return {along, -20.4 + 40.8 * c, 0.5};
      case 1:
        return {20.5, along, up};
      case 2:
        return {-20.5, along, up};
      case 3:
        return {along, 20.5, up};
      case 4:
        return {along, -20.5, up};
      default:
        return c < 0.5 ? Eigen::Vector3d(6.5, 8.5 + 3.9 * a, 0.5 + 2.5 * b)
                       : Eigen::Vector3d(6.5 + 3.9 * a, 8.5, 0.5 + 2.5 * b);
    }
  }

  LidarSweep sweep(StampNs stamp) {
    LidarSweep sweep;
    sweep.stamp = stamp;
    const Eigen::Isometry3d T_lidar_map = (T_map_imu_ * EstimatorParams{}.T_imu_lidar).inverse();
    std::normal_distribution<double> noise(0.0, 0.01);
    for (std::size_t i = 0; i < surface_.size(); ++i) {
      const Eigen::Vector3d p =
          T_lidar_map * surface_[i] + Eigen::Vector3d(noise(rng_), noise(rng_), noise(rng_));
      const auto time = static_cast<float>(toSeconds(kSweepSpan) * static_cast<double>(i) /
                                           static_cast<double>(surface_.size()));
      sweep.points.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()),
                              static_cast<float>(p.z()), 100.0F, static_cast<std::uint16_t>(i % 32),
                              time});
    }
    sweep_stamp_ = stamp + kSweepPeriod;
    return sweep;
  }

  StampNs end_;
  Eigen::Isometry3d T_map_imu_;
  std::vector<Eigen::Vector3d> surface_;  ///< in `map`
  std::mt19937 rng_{5};
  bool started_ = false;
  bool sweep_due_ = false;
  StampNs imu_stamp_ = 0;
  StampNs sweep_stamp_ = 900'000'000;  ///< of the next sweep: the first ends after 1 s of IMU
};

}  // namespace duloc::core::testing
