// The coarse pose search on the prior map: from metres off (a rough start pose, or the IMU alone
// across a LiDAR outage) it returns a pose within the grid's resolution of the truth, and it
// leaves a right pose where it is.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "duloc/core/pose_search.hpp"
#include "duloc/core/so3.hpp"

namespace duloc::core {
namespace {

/// A vertical wall from `a` to `b` (x, y) up to 4 m high, and the ground.
struct Wall {
  Eigen::Vector2d a, b;
};

const std::vector<Wall> kWalls = {{{10.0, -12.0}, {10.0, 12.0}},  // east
                                  {{-12.0, 8.0}, {10.0, 8.0}},    // north
                                  {{-7.0, -9.0}, {-7.0, -2.0}},   // a short wall to the west
                                  {{2.0, -6.0}, {6.0, -6.0}}};    // a container to the south

PriorPlane plane(const Eigen::Vector3d& centroid, const Eigen::Vector3d& normal) {
  PriorPlane p;
  p.centroid = centroid.cast<float>();
  p.normal = normal.normalized().cast<float>();
  p.thickness = 0.02F;
  p.planarity = 0.9F;
  p.point_count = 50;
  return p;
}

/// One plane per 1 m voxel of every wall and of the ground around the origin.
PriorMap scene() {
  std::vector<PriorPlane> planes;
  for (const Wall& w : kWalls) {
    const Eigen::Vector2d along = (w.b - w.a).normalized();
    const Eigen::Vector3d normal(-along.y(), along.x(), 0.0);
    for (double s = 0.5; s < (w.b - w.a).norm(); s += 1.0) {
      for (double z = 0.5; z < 4.0; z += 1.0) {
        const Eigen::Vector2d xy = w.a + s * along;
        planes.push_back(plane(Eigen::Vector3d(xy.x(), xy.y(), z), normal));
      }
    }
  }
  for (int ix = -12; ix < 12; ++ix) {
    for (int iy = -12; iy < 12; ++iy) {
      planes.push_back(plane(Eigen::Vector3d(ix + 0.5, iy + 0.5, 0.0), Eigen::Vector3d::UnitZ()));
    }
  }
  PriorMap map;
  map.setTile(1, planes);
  return map;
}

/// Points on the walls and the ground, in the `lidar` frame of the true state.
std::vector<TimedPoint> sweepFrom(const State& truth) {
  std::vector<Eigen::Vector3d> points_map;
  for (const Wall& w : kWalls) {
    const Eigen::Vector2d along = (w.b - w.a).normalized();
    for (double s = 0.1; s < (w.b - w.a).norm(); s += 0.37) {
      for (double z = 0.2; z < 3.8; z += 0.6)
        points_map.emplace_back((w.a + s * along).x(), (w.a + s * along).y(), z);
    }
  }
  for (double x = -9.0; x < 9.0; x += 1.3) {
    for (double y = -9.0; y < 7.0; y += 1.3) points_map.emplace_back(x, y, 0.0);
  }
  std::vector<TimedPoint> points;
  for (const Eigen::Vector3d& p_map : points_map) {
    const Eigen::Vector3d p_imu = truth.R_map_imu.transpose() * (p_map - truth.p_map_imu);
    points.push_back({truth.R_imu_lidar.transpose() * (p_imu - truth.p_imu_lidar), 0.0});
  }
  return points;
}

State trueState() {
  State x;
  x.R_map_imu = expSO3(Eigen::Vector3d(0.0, 0.0, 0.3));
  x.p_map_imu = Eigen::Vector3d(0.3, -0.2, 0.4);
  x.p_imu_lidar = Eigen::Vector3d(-0.6, 0.2, 0.35);
  return x;
}

TEST(PoseSearch, FindsAVehicleMetresOffWithinTheGridResolution) {
  const PriorMap map = scene();
  const State truth = trueState();
  const auto points = sweepFrom(truth);
  State guess = truth;
  guess.p_map_imu += Eigen::Vector3d(2.4, -1.6, 0.0);  // dead reckoning after a LiDAR outage
  guess.R_map_imu = expSO3(Eigen::Vector3d(0.0, 0.0, 0.03)) * truth.R_map_imu;
  const PoseSearchResult found = searchPose(map, guess, points, 4.0, 0.5);
  EXPECT_GT(found.score, found.start_score + 50);
  EXPECT_LT((found.state.p_map_imu - truth.p_map_imu).head<2>().norm(),
            0.36);  // half a grid diagonal
  EXPECT_LT(logSO3(truth.R_map_imu.transpose() * found.state.R_map_imu).norm(),
            0.011);  // one yaw step
}

TEST(PoseSearch, LeavesARightPoseWhereItIs) {
  const PriorMap map = scene();
  const State truth = trueState();
  const PoseSearchResult found = searchPose(map, truth, sweepFrom(truth), 4.0, 0.5);
  EXPECT_EQ(found.score, found.start_score);
  EXPECT_LT((found.state.p_map_imu - truth.p_map_imu).norm(), 1e-9);
}

}  // namespace
}  // namespace duloc::core
