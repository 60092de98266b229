// Property tests of the SO(3) helpers at identity, near identity, random points and near pi.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "duloc/core/so3.hpp"

namespace duloc::core {
namespace {

std::vector<Eigen::Vector3d> samplePoints() {
  std::vector<Eigen::Vector3d> points = {
      Eigen::Vector3d::Zero(), Eigen::Vector3d(1e-9, -2e-9, 3e-9),
      Eigen::Vector3d(1e-6, 0.0, -1e-6), Eigen::Vector3d(0.0, 0.0, 3.1)};
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 20; ++i) {
    Eigen::Vector3d v(unit(rng), unit(rng), unit(rng));
    points.push_back(v.normalized() * 3.0 * std::abs(unit(rng)));
  }
  return points;
}

TEST(So3, HatIsCrossProduct) {
  const Eigen::Vector3d a(1.0, -2.0, 0.5);
  const Eigen::Vector3d b(0.3, 0.7, -1.1);
  EXPECT_TRUE((hat(a) * b).isApprox(a.cross(b)));
}

TEST(So3, LogInvertsExp) {
  for (const Eigen::Vector3d& phi : samplePoints()) {
    const Eigen::Matrix3d R = expSO3(phi);
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_NEAR((logSO3(R) - phi).norm(), 0.0, 1e-9) << phi.transpose();
  }
}

TEST(So3, RightJacobianMatchesNumericPerturbation) {
  const double step = 1e-6;
  for (const Eigen::Vector3d& phi : samplePoints()) {
    const Eigen::Matrix3d Jr = rightJacobianSO3(phi);
    Eigen::Matrix3d numeric;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = Eigen::Vector3d::Unit(k) * step;
      // Exp(phi)^-1 Exp(phi + d) = Exp(Jr d)
      numeric.col(k) = logSO3(expSO3(phi).transpose() * expSO3(phi + d)) / step;
    }
    EXPECT_NEAR((Jr - numeric).norm(), 0.0, 1e-5) << phi.transpose();
    EXPECT_NEAR((rightJacobianInverseSO3(phi) * Jr - Eigen::Matrix3d::Identity()).norm(), 0.0,
                1e-8);
  }
}

}  // namespace
}  // namespace duloc::core
