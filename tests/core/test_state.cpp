// Property tests of the state manifold (paper eq. (3)): boxplus/boxminus inverse each other,
// gravity keeps its norm, and the tangent basis is orthonormal and orthogonal to g.
#include <gtest/gtest.h>

#include <random>

#include "core_test_states.hpp"

namespace duloc::core {
namespace {

using testing::randomState;
using testing::randomStep;

TEST(State, BoxplusOfZeroIsIdentity) {
  std::mt19937 rng(1);
  const State x = randomState(rng);
  EXPECT_NEAR(x.boxplus(ErrorVector::Zero()).boxminus(x).norm(), 0.0, 1e-12);
}

TEST(State, BoxminusInvertsBoxplus) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const State x = randomState(rng);
    for (double scale : {1e-6, 1e-3, 0.3}) {
      const ErrorVector dx = randomStep(rng, scale);
      const ErrorVector back = x.boxplus(dx).boxminus(x);
      EXPECT_NEAR((back - dx).norm(), 0.0, 1e-9 * std::max(1.0, dx.norm())) << "scale " << scale;
    }
  }
}

TEST(State, GravityKeepsItsNorm) {
  std::mt19937 rng(3);
  const State x = randomState(rng);
  const State y = x.boxplus(randomStep(rng, 0.5));
  EXPECT_NEAR(y.g_map.norm(), x.g_map.norm(), 1e-12);
}

TEST(State, GravityBasisIsOrthonormalTangent) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d g = randomState(rng).g_map;
    const Eigen::Matrix<double, 3, 2> B = gravityTangentBasis(g);
    EXPECT_NEAR((B.transpose() * B - Eigen::Matrix2d::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((B.transpose() * g).norm(), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace duloc::core
