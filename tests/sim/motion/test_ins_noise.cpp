// The ideal survey INS: the stated sigma, zero mean, smooth, seeded, and nothing when off.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/sim/motion/ins_noise.hpp"

namespace duloc::sim {
namespace {

Trajectory straightDrive(double duration_s) {
  std::vector<StampedPose> poses;
  for (int k = 0; k * 0.02 <= duration_s; ++k) {
    StampedPose pose;
    pose.stamp = 5 * kNsPerSecond + k * 20'000'000LL;
    pose.position = Eigen::Vector3d(3.0 * k * 0.02, 1.0, 0.5);
    pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
    poses.push_back(pose);
  }
  return Trajectory(std::move(poses));
}

struct ErrorSeries {
  std::vector<Eigen::Vector3d> position;
  std::vector<Eigen::Vector3d> angle;
};

ErrorSeries errors(const Trajectory& truth, const Trajectory& noisy) {
  ErrorSeries out;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    out.position.push_back(noisy.poses()[i].position - truth.poses()[i].position);
    const Eigen::AngleAxisd d(noisy.poses()[i].orientation *
                              truth.poses()[i].orientation.inverse());
    out.angle.push_back(d.angle() * d.axis());
  }
  return out;
}

TEST(InsNoise, HasTheStatedSigmaAndZeroMeanPerAxis) {
  const Trajectory truth = straightDrive(3600.0);
  InsNoiseParams params;
  params.position_sigma_m = 0.015;
  params.angle_sigma_rad = 0.05 * kRadPerDeg;
  params.seed = 11;
  const ErrorSeries e = errors(truth, addInsNoise(truth, params));
  for (int axis = 0; axis < 3; ++axis) {
    double sum = 0.0, sum_sq = 0.0, angle_sum = 0.0, angle_sq = 0.0;
    for (std::size_t i = 0; i < e.position.size(); ++i) {
      sum += e.position[i][axis];
      sum_sq += e.position[i][axis] * e.position[i][axis];
      angle_sum += e.angle[i][axis];
      angle_sq += e.angle[i][axis] * e.angle[i][axis];
    }
    const double n = static_cast<double>(e.position.size());
    // An hour is ~700 correlation times: the sample sigma is good to about 10 %.
    EXPECT_NEAR(std::sqrt(sum_sq / n), 0.015, 0.3 * 0.015) << "axis " << axis;
    EXPECT_NEAR(sum / n, 0.0, 0.3 * 0.015) << "axis " << axis;
    EXPECT_NEAR(std::sqrt(angle_sq / n), params.angle_sigma_rad, 0.3 * params.angle_sigma_rad)
        << "axis " << axis;
    EXPECT_NEAR(angle_sum / n, 0.0, 0.3 * params.angle_sigma_rad) << "axis " << axis;
  }
}

TEST(InsNoise, IsSmoothBetweenPoses) {
  const Trajectory truth = straightDrive(600.0);
  InsNoiseParams params;
  const ErrorSeries e = errors(truth, addInsNoise(truth, params));
  double largest_step = 0.0;
  for (std::size_t i = 1; i < e.position.size(); ++i) {
    largest_step = std::max(largest_step, (e.position[i] - e.position[i - 1]).norm());
  }
  // White noise of the same sigma would jump by ~sigma every 20 ms.
  EXPECT_LT(largest_step, 0.1 * params.position_sigma_m);
}

TEST(InsNoise, IsSeededAndOffWhenZero) {
  const Trajectory truth = straightDrive(20.0);
  InsNoiseParams params;
  params.seed = 3;
  const Trajectory a = addInsNoise(truth, params);
  const Trajectory b = addInsNoise(truth, params);
  params.seed = 4;
  const Trajectory c = addInsNoise(truth, params);
  EXPECT_EQ(a.poses()[100].position, b.poses()[100].position);
  EXPECT_NE(a.poses()[100].position, c.poses()[100].position);
  EXPECT_GT((a.poses()[100].position - truth.poses()[100].position).norm(), 1e-5);

  params.position_sigma_m = 0.0;
  params.angle_sigma_rad = 0.0;
  const Trajectory off = addInsNoise(truth, params);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_EQ(off.poses()[i].position, truth.poses()[i].position);
    EXPECT_TRUE(off.poses()[i].orientation.isApprox(truth.poses()[i].orientation));
  }
}

TEST(InsNoise, RejectsBadParameters) {
  InsNoiseParams params;
  params.position_sigma_m = -0.01;
  EXPECT_THROW(params.validate(), std::invalid_argument);
  params = {};
  params.correlation_time_s = 0.0;
  EXPECT_THROW(addInsNoise(straightDrive(1.0), params), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::sim
