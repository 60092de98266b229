// Ground truth T_map_imu at 50 Hz with velocities in the imu frame, and the perturbed initial pose.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/sim/motion/ground_truth.hpp"
#include "motion_test_scenes.hpp"

namespace duloc::sim {
namespace {

constexpr StampNs kT0 = 1'700'000'000'000'000'000LL;

struct Scene {
  LaneGraph graph = testing::gridGraph(4, 4, 60.0);
  Terrain terrain = testing::portTerrain();
  VehicleRig rig;
  VehicleTrajectory traj;
  Scene() {
    rig.T_lidar_imu.linear() =
        Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    traj = planVehicleTrajectory(graph, terrain, rig, MotionLimits{}, 60.0, 2, 5);
  }
};

TEST(GroundTruth, FiftyHertzImuPosesAndVelocities) {
  const Scene scene;
  const std::vector<GroundTruthOdom> gt = sampleGroundTruth(scene.traj, scene.rig.T_lidar_imu, kT0);
  ASSERT_EQ(gt.size(), 3001u);
  for (std::size_t i = 0; i < gt.size(); ++i) {
    EXPECT_EQ(gt[i].pose.stamp, kT0 + static_cast<StampNs>(i) * 20'000'000);
    const double t = toSeconds(gt[i].pose.stamp - kT0);
    const Eigen::Isometry3d expected = scene.traj.poseAt(t) * scene.rig.T_lidar_imu;
    EXPECT_TRUE(gt[i].pose.transform().isApprox(expected, 1e-9)) << t;
  }
  // Velocity and angular velocity of the imu frame, in the imu frame, match finite differences.
  const double h = 1e-4;
  for (std::size_t i = 150; i + 1 < gt.size(); i += 97) {
    const double t = toSeconds(gt[i].pose.stamp - kT0);
    const GroundTruthOdom before = groundTruthAt(scene.traj, scene.rig.T_lidar_imu, kT0, t - h);
    const GroundTruthOdom after = groundTruthAt(scene.traj, scene.rig.T_lidar_imu, kT0, t + h);
    const Eigen::Matrix3d R = gt[i].pose.orientation.toRotationMatrix();
    const Eigen::Vector3d v_num =
        R.transpose() * (after.pose.position - before.pose.position) / (2 * h);
    EXPECT_LT((gt[i].v_imu - v_num).norm(), 1e-6) << t;
    const Eigen::AngleAxisd turn(before.pose.orientation.toRotationMatrix().transpose() *
                                 after.pose.orientation.toRotationMatrix());
    EXPECT_LT((gt[i].w_imu - turn.angle() * turn.axis() / (2 * h)).norm(), 1e-6) << t;
  }
  EXPECT_GT(gt.back().v_imu.norm(), 1.0) << "the vehicle should be driving at the end";
  EXPECT_EQ(toTrajectory(gt).size(), gt.size());
}

TEST(InitialPose, PerturbationMatchesItsCovariance) {
  const Scene scene;
  const InitialPoseNoise noise;
  const Eigen::Isometry3d truth = scene.traj.poseAt(0.0) * scene.rig.T_lidar_imu;
  const int trials = 2000;
  Eigen::Matrix<double, 6, 1> sum_sq = Eigen::Matrix<double, 6, 1>::Zero();
  for (int seed = 0; seed < trials; ++seed) {
    const InitialPose pose = makeInitialPose(scene.traj, scene.rig.T_lidar_imu, kT0, noise,
                                             static_cast<std::uint64_t>(seed));
    EXPECT_EQ(pose.pose.stamp, kT0);
    const Eigen::Isometry3d T = pose.pose.transform();
    const Eigen::AngleAxisd d(T.rotation() * truth.rotation().transpose());  // error about map axes
    Eigen::Matrix<double, 6, 1> e;
    e << T.translation() - truth.translation(), d.angle() * d.axis();
    sum_sq += e.cwiseProduct(e);
    if (seed == 0) {
      const Eigen::Matrix<double, 6, 1> sigma =
          (Eigen::Matrix<double, 6, 1>() << noise.sigma_x, noise.sigma_y, noise.sigma_z,
           noise.sigma_roll, noise.sigma_pitch, noise.sigma_yaw)
              .finished();
      EXPECT_TRUE(pose.covariance.isApprox(
          Eigen::Matrix<double, 6, 6>(sigma.cwiseProduct(sigma).asDiagonal())));
    }
  }
  const Eigen::Matrix<double, 6, 1> measured = (sum_sq / trials).cwiseSqrt();
  EXPECT_NEAR(measured(0), noise.sigma_x, 0.1 * noise.sigma_x);
  EXPECT_NEAR(measured(1), noise.sigma_y, 0.1 * noise.sigma_y);
  EXPECT_NEAR(measured(2), noise.sigma_z, 0.1 * noise.sigma_z);
  EXPECT_NEAR(measured(3), noise.sigma_roll, 0.1 * noise.sigma_roll);
  EXPECT_NEAR(measured(4), noise.sigma_pitch, 0.1 * noise.sigma_pitch);
  EXPECT_NEAR(measured(5), noise.sigma_yaw, 0.1 * noise.sigma_yaw);
  // Deterministic for a seed.
  EXPECT_TRUE(
      makeInitialPose(scene.traj, scene.rig.T_lidar_imu, kT0, noise, 4)
          .pose.transform()
          .isApprox(
              makeInitialPose(scene.traj, scene.rig.T_lidar_imu, kT0, noise, 4).pose.transform(),
              0.0));
}

}  // namespace
}  // namespace duloc::sim
