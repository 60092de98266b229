// The realistic VLP-16: range noise sigma at 10 m and 60 m is Eq. L1's, dropouts on a dark wall
// happen at Eq. L2's rate, per-laser range and elevation offsets move the returns as drawn, mixed
// pixels fall between the two surfaces of an edge, and without realism nothing changes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "duloc/common/angles.hpp"
#include "duloc/sim/world/lidar_error_model.hpp"
#include "duloc/sim/world/lidar_simulator.hpp"
#include "world_test_utils.hpp"

namespace duloc::sim {
namespace {

constexpr StampNs kStamp = 1'767'225'600LL * kNsPerSecond;

PoseAtTime standingAtOrigin(const VehicleRig& rig) {
  return [T = test::pose(0.0, 0.0, rig.body.lidar_height)](double) { return T; };
}

/// Flat world with a 200 m wide, 12 m tall wall whose near face is the plane x = `face_x`.
World wallWorld(double face_x, std::uint32_t& wall_id) {
  World world = test::makeFlatWorld(150.0);
  wall_id = world.addObject(
      ObjectKind::kBuilding,
      {boxShape(Eigen::Vector3d(face_x + 0.25, 0.0, 6.0), Eigen::Vector3d(0.5, 200.0, 12.0))});
  return world;
}

/// Noise only: no dropouts, no mixed pixels, sigma independent of incidence.
LidarErrorModel noiseOnly() {
  LidarErrorModel m;
  m.signal_min = 0.0;
  m.grazing_cos_min = 0.0;
  m.mixed_pixel_threshold_m = 1e9;
  m.min_cos_incidence = 1.0;
  return m;
}

struct WallReturn {
  double measured = 0.0;    ///< [m] |p_head|
  double true_range = 0.0;  ///< [m] along the datasheet beam to the wall plane
  double cos_incidence = 0.0;
  int ring = 0;
};

/// Head 0's returns off the wall, with the true range of each beam (datasheet angles).
std::vector<WallReturn> wallReturns(const World& world, std::uint32_t wall_id, double face_x,
                                    const LidarParams& params) {
  const PortScene scene(world);
  const VehicleRig rig;
  LidarSimulator lidar(scene, rig, params);
  const std::vector<LidarSweep> sweeps = lidar.scan(kStamp, 0.0, standingAtOrigin(rig));
  const Eigen::Isometry3d T_lidar_head = vlp16::T_lidar_head(rig, 0);
  std::vector<WallReturn> out;
  const LidarSweep& sweep = sweeps.at(0);
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    if (sweep.object_ids[i] != wall_id) continue;
    const LidarPoint& p = sweep.points[i];
    const Eigen::Vector3d p_head(p.x, p.y, p.z);
    const Eigen::Vector3d d_lidar = T_lidar_head.linear() * p_head.normalized();
    WallReturn r;
    r.measured = p_head.norm();
    r.true_range = (face_x - T_lidar_head.translation().x()) / d_lidar.x();
    r.cos_incidence = std::abs(d_lidar.x());
    r.ring = p.ring;
    out.push_back(r);
  }
  return out;
}

double residualSigma(const std::vector<WallReturn>& returns, double low, double high,
                     double& mean_range) {
  double sum = 0.0, sum2 = 0.0, range = 0.0;
  int n = 0;
  for (const WallReturn& r : returns) {
    if (r.true_range < low || r.true_range > high) continue;
    const double e = r.measured - r.true_range;
    sum += e;
    sum2 += e * e;
    range += r.true_range;
    ++n;
  }
  EXPECT_GT(n, 500) << "returns between " << low << " and " << high << " m";
  mean_range = range / n;
  return std::sqrt(sum2 / n - (sum / n) * (sum / n));
}

TEST(LidarRealism, RangeNoiseSigmaAtTenAndSixtyMetres) {
  LidarParams params;
  params.realism = LidarRealism{noiseOnly(), {}};
  const LidarErrorModel& m = params.realism->model;
  for (double head_range : {10.0, 60.0}) {
    std::uint32_t wall = 0;
    const double face_x = 7.2 + head_range;  // head 0 sits at x = 7.2 m
    const World world = wallWorld(face_x, wall);
    double mean_range = 0.0;
    const double sigma = residualSigma(wallReturns(world, wall, face_x, params), head_range,
                                       1.15 * head_range, mean_range);
    const double expected =
        m.range_sigma_a_m + m.range_sigma_b * mean_range;  // Eq. L1 at cos = 1 floor
    EXPECT_NEAR(sigma, expected, 0.07 * expected) << head_range << " m";
  }
}

TEST(LidarRealism, RangeSigmaGrowsAsIncidenceGrazes) {
  const LidarErrorModel m;
  EXPECT_DOUBLE_EQ(rangeSigma(m, 10.0, 1.0), m.range_sigma_a_m + 10.0 * m.range_sigma_b);
  EXPECT_DOUBLE_EQ(rangeSigma(m, 10.0, 0.5), 2.0 * rangeSigma(m, 10.0, 1.0));
  EXPECT_DOUBLE_EQ(rangeSigma(m, 10.0, 0.01), rangeSigma(m, 10.0, m.min_cos_incidence));
}

TEST(LidarRealism, DarkWallDropsReturnsAtTheModelledRate) {
  std::uint32_t wall = 0;
  const double face_x = 7.2 + 60.0;
  const World world = wallWorld(face_x, wall);
  LidarParams ideal;
  LidarParams dark;
  dark.realism = LidarRealism{noiseOnly(), {}};
  dark.realism->model.signal_min = LidarErrorModel{}.signal_min;
  dark.realism->model.grazing_cos_min = LidarErrorModel{}.grazing_cos_min;
  const float reflectivity = 0.02F;
  ideal.reflectivity[static_cast<std::size_t>(ObjectKind::kBuilding)] = reflectivity;
  dark.reflectivity = ideal.reflectivity;
  const std::vector<WallReturn> all = wallReturns(world, wall, face_x, ideal);
  double expected = 0.0;
  for (const WallReturn& r : all)
    expected += returnProbability(dark.realism->model, reflectivity, r.cos_incidence, r.true_range);
  const auto kept = static_cast<double>(wallReturns(world, wall, face_x, dark).size());
  ASSERT_GT(all.size(), 1000U);
  EXPECT_LT(kept, 0.9 * static_cast<double>(all.size()));
  // Binomial scatter of a few thousand rays: ~1 %; 4 % tolerance.
  EXPECT_NEAR(kept, expected, 0.04 * expected);
}

TEST(LidarRealism, ReturnProbabilityEdges) {
  const LidarErrorModel m;
  EXPECT_EQ(returnProbability(m, 0.5, 1.0, 10.0), 1.0);                      // bright and near
  EXPECT_EQ(returnProbability(m, 0.5, 0.5 * m.grazing_cos_min, 10.0), 0.0);  // grazing
  EXPECT_EQ(returnProbability(m, 0.01, 1.0, 99.0), 0.0);                     // dark and far
  EXPECT_NEAR(returnProbability(m, m.signal_min, 1.0, 100.0), 0.5, 1e-12);   // at the threshold
}

TEST(LidarRealism, PerLaserRangeAndElevationOffsetsMoveTheReturns) {
  std::uint32_t wall = 0;
  const double face_x = 7.2 + 20.0;
  const World world = wallWorld(face_x, wall);
  LidarErrorModel exact = noiseOnly();
  exact.range_sigma_a_m = exact.range_sigma_b = 0.0;
  LidarParams params;
  params.realism = LidarRealism{exact, {}};
  constexpr int kLaser = 5;  // +5 deg
  params.realism->lasers[0][kLaser].range_offset_m = 0.05;
  params.realism->lasers[0][kLaser + 2].elevation_offset_rad = degToRad(0.3);
  double offset_sum = 0.0, other_sum = 0.0, tilted = 0.0;
  int offset_n = 0, other_n = 0, tilted_n = 0;
  for (const WallReturn& r : wallReturns(world, wall, face_x, params)) {
    const double e = r.measured - r.true_range;
    if (r.ring == vlp16::ringOf(kLaser)) {
      offset_sum += e;
      ++offset_n;
    } else if (r.ring == vlp16::ringOf(kLaser + 2)) {
      tilted += e / r.true_range;
      ++tilted_n;
    } else {
      other_sum += e;
      ++other_n;
    }
  }
  ASSERT_GT(offset_n, 100);
  ASSERT_GT(tilted_n, 100);
  EXPECT_NEAR(offset_sum / offset_n, 0.05, 1e-4);
  EXPECT_NEAR(other_sum / other_n, 0.0, 1e-4);
  // A beam tilted up by d meets a vertical wall further away: r_true / r_nominal = cos(e) / cos(e +
  // d).
  const double e = vlp16::elevation(kLaser + 2);
  const double d = degToRad(0.3);
  EXPECT_NEAR(tilted / tilted_n, std::cos(e) / std::cos(e + d) - 1.0, 2e-5);
}

TEST(LidarRealism, MixedPixelsFallBetweenTheTwoSurfaces) {
  // A thin post 10 m in front of head 0 before the wall at 40 m: its edges mix.
  std::uint32_t wall = 0;
  const double face_x = 7.2 + 40.0;
  World world = wallWorld(face_x, wall);
  const Eigen::Vector3d head(7.2, 1.3, 0.0);
  const std::uint32_t post = world.addObject(
      ObjectKind::kLampPost, {cylinderShape(head + Eigen::Vector3d(10.0, 0.0, 4.0), 0.3, 8.0)});
  (void)post;
  LidarParams params;
  params.realism = LidarRealism{noiseOnly(), {}};
  params.realism->model.range_sigma_a_m = params.realism->model.range_sigma_b = 0.0;
  params.realism->model.mixed_pixel_threshold_m = LidarErrorModel{}.mixed_pixel_threshold_m;
  const PortScene scene(world);
  const VehicleRig rig;
  auto between = [&](const LidarParams& p) {
    LidarSimulator lidar(scene, rig, p);
    int count = 0;
    const Eigen::Isometry3d T_lidar_head = vlp16::T_lidar_head(rig, 0);
    const std::vector<LidarSweep> heads =
        lidar.scan(kStamp, 0.0, standingAtOrigin(rig));  // kept: points refer into it
    for (const LidarPoint& point : heads.at(0).points) {
      const Eigen::Vector3d p_head(point.x, point.y, point.z);
      const Eigen::Vector3d p_lidar = T_lidar_head * p_head;
      const double range = p_head.norm();
      // Towards the post, above the head: neither the post (10 m) nor the wall (40 m) is there.
      if (p_head.z() > 0.0 && range > 10.5 && range < 38.0 && std::abs(p_lidar.y() - 1.3) < 3.0)
        ++count;
    }
    return count;
  };
  EXPECT_EQ(between(LidarParams{}), 0);
  EXPECT_GT(between(params), 0);
}

TEST(LidarRealism, DrawnLaserOffsetsHaveTheirSigma) {
  const LidarErrorModel m;
  double elevation = 0.0, azimuth = 0.0, range = 0.0;
  constexpr int kHeads = 500;  // 8000 lasers
  for (int h = 0; h < kHeads; ++h) {
    for (const LaserCalibration& laser :
         drawLaserCalibration(m, 7 + static_cast<std::uint64_t>(h))) {
      elevation += laser.elevation_offset_rad * laser.elevation_offset_rad;
      azimuth += laser.azimuth_offset_rad * laser.azimuth_offset_rad;
      range += laser.range_offset_m * laser.range_offset_m;
    }
  }
  const double n = kHeads * vlp16::kLasers;
  EXPECT_NEAR(std::sqrt(elevation / n), m.elevation_offset_sigma_rad,
              0.04 * m.elevation_offset_sigma_rad);
  EXPECT_NEAR(std::sqrt(azimuth / n), m.azimuth_offset_sigma_rad,
              0.04 * m.azimuth_offset_sigma_rad);
  EXPECT_NEAR(std::sqrt(range / n), m.range_offset_sigma_m, 0.04 * m.range_offset_sigma_m);
}

}  // namespace
}  // namespace duloc::sim
