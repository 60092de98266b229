// LidarSimulator: point counts, own-body mask, per-point time and ring, determinism, labels of
// moving instances, a wall's plane within the noise, and motion distortion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "duloc/common/angles.hpp"
#include "duloc/sim/world/fused_sweep.hpp"
#include "duloc/sim/world/lidar_simulator.hpp"
#include "duloc/sim/world/standard_prototypes.hpp"
#include "duloc/sim/world/structure_shapes.hpp"
#include "duloc/sim/world/world_generator.hpp"
#include "world_test_utils.hpp"

namespace duloc::sim {
namespace {

constexpr StampNs kStamp = 1'767'225'600LL * kNsPerSecond;

/// A vehicle standing still at (x, y) on a flat world, heading along +x.
PoseAtTime standing(double x, double y, const VehicleRig& rig, double ground = 0.0) {
  return [T = test::pose(x, y, ground + rig.body.lidar_height)](double) { return T; };
}

/// Flat world with a 60 m wide, 12 m tall wall whose near face is the plane x = `face_x`.
World wallWorld(double face_x, std::uint32_t& wall_id) {
  World world = test::makeFlatWorld(150.0);
  wall_id = world.addObject(
      ObjectKind::kBuilding,
      {boxShape(Eigen::Vector3d(face_x + 0.25, 0.0, 6.0), Eigen::Vector3d(0.5, 60.0, 12.0))});
  return world;
}

/// Both heads' sweeps of one revolution in `lidar`, as the fused sweep of older bags.
LidarSweep fusedScan(LidarSimulator& lidar, StampNs stamp, double start_s, const PoseAtTime& pose) {
  return fuseHeadSweeps(lidar.scan(stamp, start_s, pose), lidar.rig());
}

bool samePoint(const LidarPoint& a, const LidarPoint& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.intensity == b.intensity && a.ring == b.ring &&
         a.time == b.time;
}

/// Least-squares slope of y over x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / static_cast<double>(y.size());
  double sxy = 0.0;
  double sxx = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxy / sxx;
}

class YardSweep : public ::testing::Test {
 protected:
  YardSweep() : world_(generateWorld(WorldPreset::kYard, 3)), scene_(world_) {
    // The intersection nearest the middle of the blocks (the aisle between the block rows):
    // containers all around.
    Eigen::AlignedBox2d yard;
    for (const ContainerBlock& block : world_.blocks) yard.extend(block.footprint);
    Eigen::Vector2d node = world_.lanes.nodes.front();
    for (const Eigen::Vector2d& candidate : world_.lanes.nodes) {
      if ((candidate - yard.center()).norm() < (node - yard.center()).norm()) node = candidate;
    }
    const double ground = world_.terrain.height(node.x() + 30.0, node.y());
    pose_ = standing(node.x() + 30.0, node.y(), rig_, ground);
  }
  World world_;
  PortScene scene_;
  VehicleRig rig_;
  PoseAtTime pose_;
};

TEST_F(YardSweep, PointCountIsInTheExpectedBand) {
  LidarSimulator lidar(scene_, rig_);
  const LidarSweep sweep = fusedScan(lidar, kStamp, 0.0, pose_);
  // Two heads x 16 lasers x 1808 firings = 57856 rays; about 15 % meet the own body, the sky
  // takes most upward beams. 15k-45k points for both heads in the yard.
  EXPECT_EQ(lidar.raysPerSweep() + lidar.selfMaskedRays(), 2U * 16U * 1808U);
  EXPECT_GT(lidar.selfMaskedRays(), 2000U);
  EXPECT_LT(lidar.selfMaskedRays(), 20000U);
  EXPECT_GE(sweep.points.size(), 15000U);
  EXPECT_LE(sweep.points.size(), 45000U);
  EXPECT_EQ(sweep.object_ids.size(), sweep.points.size());
  std::size_t labelled = 0;
  for (const std::uint32_t id : sweep.object_ids) labelled += world_.find(id) != nullptr ? 1U : 0U;
  EXPECT_EQ(labelled, sweep.points.size());
}

TEST_F(YardSweep, NoPointLiesInsideTheOwnBody) {
  LidarSimulator lidar(scene_, rig_);
  const LidarSweep sweep = fusedScan(lidar, kStamp, 0.0, pose_);
  const VehicleBody& body = rig_.body;
  for (const LidarPoint& p : sweep.points) {
    const bool inside = std::abs(p.x) < 0.5 * body.length && std::abs(p.y) < 0.5 * body.width &&
                        p.z > -body.lidar_height && p.z < body.height - body.lidar_height;
    ASSERT_FALSE(inside) << p.x << " " << p.y << " " << p.z;
  }
}

TEST_F(YardSweep, PointTimesRingsAndIntensities) {
  LidarSimulator lidar(scene_, rig_);
  const LidarSweep sweep = fusedScan(lidar, kStamp, 0.0, pose_);
  ASSERT_FALSE(sweep.points.empty());
  EXPECT_EQ(sweep.points.front().time, 0.0F);
  EXPECT_GE(sweep.stamp, kStamp);
  EXPECT_LT(sweep.stamp, kStamp + 1'000'000);  // the first firings hit the ground
  std::array<float, 32> last_time{};
  last_time.fill(-1.0F);
  std::array<int, 32> per_ring{};
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    const LidarPoint& p = sweep.points[i];
    ASSERT_GE(p.time, 0.0F);
    ASSERT_LT(p.time, 0.1F);
    ASSERT_LT(p.ring, 32);
    ASSERT_GE(p.intensity, 0.0F);
    ASSERT_LE(p.intensity, 255.0F);
    if (i > 0) {
      ASSERT_GE(p.time, sweep.points[i - 1].time) << "points are in time order";
    }
    ASSERT_GT(p.time, last_time[p.ring]) << "ring " << p.ring << " repeats a time";
    last_time[p.ring] = p.time;
    ++per_ring[p.ring];
    // The head's clockwise azimuth grows with time: 2 pi per sweep.
    const int head = p.ring < 16 ? 0 : 1;
    const Eigen::Vector3d in_head =
        vlp16::T_lidar_head(rig_, head).inverse() * Eigen::Vector3d(p.x, p.y, p.z);
    const double azimuth = std::atan2(-in_head.y(), in_head.x());
    const double expected = vlp16::azimuthAt(toSeconds(sweep.stamp - kStamp) + p.time, 10.0);
    ASSERT_NEAR(std::remainder(azimuth - expected, 2.0 * M_PI), 0.0, 2e-3)
        << "ring " << p.ring << " t " << p.time;
  }
  for (int ring = 0; ring < 32; ++ring)
    EXPECT_GT(per_ring[static_cast<std::size_t>(ring)], 0) << "ring " << ring;
}

TEST_F(YardSweep, EachHeadIsItsOwnSweepInItsOwnFrame) {
  LidarSimulator lidar(scene_, rig_);
  const std::vector<LidarSweep> heads = lidar.scan(kStamp, 0.0, pose_);
  ASSERT_EQ(heads.size(), 2U);
  const LidarSweep fused = fuseHeadSweeps(heads, rig_);
  std::size_t points = 0;
  for (std::size_t h = 0; h < heads.size(); ++h) {
    const LidarSweep& sweep = heads[h];
    EXPECT_EQ(sweep.frame_id, kHeadFrames[h]);
    ASSERT_FALSE(sweep.points.empty());
    EXPECT_EQ(sweep.object_ids.size(), sweep.points.size());
    EXPECT_EQ(sweep.points.front().time, 0.0F) << "the stamp is the head's own first point";
    EXPECT_GE(sweep.stamp, kStamp);
    const Eigen::Vector3d p_lidar_head =
        vlp16::T_lidar_head(rig_, static_cast<int>(h)).translation();
    for (std::size_t i = 0; i < sweep.points.size(); ++i) {
      const LidarPoint& p = sweep.points[i];
      ASSERT_LT(p.ring, 16);
      if (i > 0) {
        ASSERT_GE(p.time, sweep.points[i - 1].time);
      }
      // In the head frame, the head is the origin: the point's range is its norm.
      const double range = Eigen::Vector3d(p.x, p.y, p.z).norm();
      ASSERT_GE(range, rig_.lidar.min_range - 0.1);
    }
    points += sweep.points.size();
    // Every head point is a fused point, moved by T_lidar_head (the fused order keeps time).
    const Eigen::Vector3d first =
        vlp16::T_lidar_head(rig_, static_cast<int>(h)) *
        Eigen::Vector3d(sweep.points[0].x, sweep.points[0].y, sweep.points[0].z);
    EXPECT_GT((first - p_lidar_head).norm(), rig_.lidar.min_range - 0.1);
  }
  EXPECT_EQ(fused.points.size(), points);
  EXPECT_EQ(fused.stamp, std::min(heads[0].stamp, heads[1].stamp));
  EXPECT_EQ(fused.frame_id, "lidar");
}

TEST_F(YardSweep, SameSeedSameSweepOtherSeedOtherNoise) {
  LidarSimulator a(scene_, rig_);
  LidarSimulator b(scene_, rig_);
  LidarParams other_params;
  other_params.noise_seed = 99;
  LidarSimulator c(scene_, rig_, other_params);
  const LidarSweep sa = fusedScan(a, kStamp, 0.0, pose_);
  const LidarSweep sb = fusedScan(b, kStamp, 0.0, pose_);
  const LidarSweep sc = fusedScan(c, kStamp, 0.0, pose_);
  ASSERT_EQ(sa.points.size(), sb.points.size());
  EXPECT_EQ(sa.stamp, sb.stamp);
  EXPECT_EQ(sa.object_ids, sb.object_ids);
  for (std::size_t i = 0; i < sa.points.size(); ++i)
    ASSERT_TRUE(samePoint(sa.points[i], sb.points[i])) << "point " << i;
  // Another noise seed moves points along their rays; the next sweep of the same simulator too.
  std::size_t differing = 0;
  for (std::size_t i = 0; i < std::min(sa.points.size(), sc.points.size()); ++i)
    differing += sa.points[i].x != sc.points[i].x ? 1U : 0U;
  EXPECT_GT(differing, sa.points.size() / 2);
  const LidarSweep next = fusedScan(a, kStamp + 100'000'000, 0.1, pose_);
  EXPECT_NE(next.points.front().x, sa.points.front().x);
}

TEST_F(YardSweep, DeadHeadGivesOnlyTheOtherHeadsRings) {
  LidarParams params;
  params.head_enabled = {true, false};
  LidarSimulator lidar(scene_, rig_, params);
  LidarSimulator both(scene_, rig_);
  const LidarSweep sweep = fusedScan(lidar, kStamp, 0.0, pose_);
  ASSERT_FALSE(sweep.points.empty());
  for (const LidarPoint& p : sweep.points) ASSERT_LT(p.ring, 16);
  EXPECT_LT(sweep.points.size(), fusedScan(both, kStamp, 0.0, pose_).points.size() * 7 / 10);
  // The rig is point-symmetric, so each head casts half of the rays.
  EXPECT_NEAR(static_cast<double>(lidar.raysPerSweep()) * 2.0,
              static_cast<double>(both.raysPerSweep()),
              0.01 * static_cast<double>(both.raysPerSweep()));
}

TEST(LidarSimulator, PoseIsEvaluatedOncePerFiring) {
  const World world = test::makeFlatWorld();
  const PortScene scene(world);
  const VehicleRig rig;
  LidarSimulator lidar(scene, rig);
  int calls = 0;
  double last_t = -1.0;
  bool increasing = true;
  fusedScan(lidar, kStamp, 5.0, [&](double t) {
    ++calls;
    increasing = increasing && t > last_t;
    last_t = t;
    return test::pose(0.0, 0.0, rig.body.lidar_height);
  });
  EXPECT_EQ(calls, lidar.firingsPerSweep());
  EXPECT_TRUE(increasing);
  EXPECT_NEAR(last_t, 5.0 + (lidar.firingsPerSweep() - 1) * vlp16::kFiringCycle, 1e-9);
}

TEST(LidarSimulator, MovingInstanceShowsItsIdUntilDisabled) {
  const World world = test::makeFlatWorld();
  PortScene scene(world);
  const VehicleRig rig;
  const StandardPrototypes prototypes = registerStandardPrototypes(scene, rig.body, world.layout);
  const InstanceId other =
      scene.createInstance(prototypes.truck, 777, test::pose(0.0, 12.0, 2.0));  // box centre
  scene.commit();
  LidarSimulator lidar(scene, rig);
  const PoseAtTime here = standing(0.0, 0.0, rig);
  const LidarSweep sweep = fusedScan(lidar, kStamp, 0.0, here);
  std::size_t on_truck = 0;
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    if (sweep.object_ids[i] != 777U) continue;
    ++on_truck;
    const LidarPoint& p = sweep.points[i];
    // Body frame = map here, shifted up by the lidar height: the truck spans y 10.75..13.25.
    EXPECT_GT(p.y, 10.75 - 0.1);
    EXPECT_LT(p.y, 13.25 + 0.1);
    EXPECT_LT(p.z + rig.body.lidar_height, 4.0 + 0.1);
    EXPECT_GT(p.z + rig.body.lidar_height, -0.1);
  }
  EXPECT_GT(on_truck, 300U);
  scene.setEnabled(other, false);
  scene.commit();
  const LidarSweep without = fusedScan(lidar, kStamp, 0.0, here);
  EXPECT_EQ(std::count(without.object_ids.begin(), without.object_ids.end(), 777U), 0);
  EXPECT_GT(std::count(without.object_ids.begin(), without.object_ids.end(), world.groundId()),
            1000);
}

TEST(LidarSimulator, OwnInstanceIsIgnoredWithoutACommit) {
  const World world = test::makeFlatWorld();
  PortScene scene(world);
  const VehicleRig rig;
  const StandardPrototypes prototypes = registerStandardPrototypes(scene, rig.body, world.layout);
  // Driving at 12 m/s; the scenario poses its instance once per sweep, at the sweep start.
  const PoseAtTime here = [&](double t) {
    return test::pose(5.0 + 12.0 * t, -3.0, rig.body.lidar_height, 0.3);
  };
  const InstanceId self = scene.createInstance(prototypes.igv, 900, here(0.0));
  const InstanceId neighbour =
      scene.createInstance(prototypes.igv, 901, test::pose(5.0, 12.0, rig.body.lidar_height));
  scene.commit();
  LidarSimulator lidar(scene, rig);
  const LidarSweep blind = fusedScan(lidar, kStamp, 0.0, here);
  // The rays that meet the body are masked, but later in the sweep the vehicle has left its
  // instance behind, and the LiDAR sees that stale copy of itself.
  EXPECT_GT(std::count(blind.object_ids.begin(), blind.object_ids.end(), 900U), 20);

  lidar.setOwnInstance(self);
  const LidarSweep ignoring = fusedScan(lidar, kStamp, 0.0, here);
  EXPECT_EQ(std::count(ignoring.object_ids.begin(), ignoring.object_ids.end(), 900U), 0);
  EXPECT_GT(std::count(ignoring.object_ids.begin(), ignoring.object_ids.end(), 901U),
            100);  // others stay

  // The same sweep as with the instance disabled and committed.
  scene.setEnabled(self, false);
  scene.commit();
  lidar.setOwnInstance(std::nullopt);
  const LidarSweep disabled = fusedScan(lidar, kStamp, 0.0, here);
  ASSERT_EQ(ignoring.points.size(), disabled.points.size());
  EXPECT_EQ(ignoring.object_ids, disabled.object_ids);
  for (std::size_t i = 0; i < disabled.points.size(); ++i)
    ASSERT_TRUE(samePoint(ignoring.points[i], disabled.points[i]));
  (void)neighbour;
  EXPECT_THROW(lidar.setOwnInstance(InstanceId{7}), std::out_of_range);
}

TEST(LidarSimulator, StaticScanOfAWallReproducesItsPlane) {
  std::uint32_t wall = 0;
  const World world = wallWorld(20.0, wall);
  const PortScene scene(world);
  const VehicleRig rig;
  LidarSimulator lidar(scene, rig);
  const LidarSweep sweep = fusedScan(lidar, kStamp, 0.0, standing(0.0, 0.0, rig));
  const double sigma = rig.lidar.range_sigma;
  std::vector<double> residuals;
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    if (sweep.object_ids[i] == wall) residuals.push_back(sweep.points[i].x - 20.0);
  }
  ASSERT_GT(residuals.size(), 500U);
  double sum = 0.0;
  double sum_sq = 0.0;
  double worst = 0.0;
  for (const double r : residuals) {
    sum += r;
    sum_sq += r * r;
    worst = std::max(worst, std::abs(r));
  }
  const double n = static_cast<double>(residuals.size());
  EXPECT_LT(std::abs(sum / n), 0.1 * sigma);  // no bias
  const double rms = std::sqrt(sum_sq / n);
  EXPECT_LT(rms, sigma);        // range noise projected on the wall normal
  EXPECT_GT(rms, 0.3 * sigma);  // but noise is there
  EXPECT_LT(worst, 4.0 * sigma);
}

TEST(LidarSimulator, MotionDistortionBendsAWallAsTheVehicleMoves) {
  std::uint32_t wall = 0;
  const World world = wallWorld(40.0, wall);
  const PortScene scene(world);
  const VehicleRig rig;
  LidarSimulator lidar(scene, rig);
  constexpr double kSpeed = 10.0;  // [m/s] towards the wall
  const double start_s = 2.0;
  const PoseAtTime driving = [&](double t) {
    return test::pose(kSpeed * t, 0.0, rig.body.lidar_height);
  };
  const LidarSweep sweep = fusedScan(lidar, kStamp, start_s, driving);
  std::vector<double> times;
  std::vector<double> x_body;
  double worst_deskewed = 0.0;
  const double t_first = start_s + toSeconds(sweep.stamp - kStamp);
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    if (sweep.object_ids[i] != wall) continue;
    const LidarPoint& p = sweep.points[i];
    times.push_back(p.time);
    x_body.push_back(p.x);
    // Put back with the pose of its own time, every point lands on the wall plane.
    const Eigen::Vector3d p_map = driving(t_first + p.time) * Eigen::Vector3d(p.x, p.y, p.z);
    worst_deskewed = std::max(worst_deskewed, std::abs(p_map.x() - 40.0));
  }
  ASSERT_GT(times.size(), 300U);
  // In the body frame the wall comes closer during the sweep: x = 40 - v t.
  EXPECT_NEAR(slope(times, x_body), -kSpeed, 0.05 * kSpeed);
  EXPECT_LT(worst_deskewed, 4.0 * rig.lidar.range_sigma + 0.01);
  const double spread = *std::max_element(x_body.begin(), x_body.end()) -
                        *std::min_element(x_body.begin(), x_body.end());
  EXPECT_GT(spread, 0.5);  // about v * (time the wall is in view)
}

TEST(LidarSimulator, GroundIntensityGrowsWithSteeperIncidence) {
  const World world = test::makeFlatWorld();
  const PortScene scene(world);
  const VehicleRig rig;
  LidarSimulator lidar(scene, rig);
  const LidarSweep sweep = fusedScan(lidar, kStamp, 0.0, standing(0.0, 0.0, rig));
  double steep = 0.0;
  double shallow = 0.0;
  int n_steep = 0;
  int n_shallow = 0;
  for (const LidarPoint& p : sweep.points) {
    if (p.ring == 0) {
      steep += p.intensity;
      ++n_steep;
    } else if (p.ring == 6) {
      shallow += p.intensity;
      ++n_shallow;
    }
  }
  ASSERT_GT(n_steep, 100);
  ASSERT_GT(n_shallow, 100);
  // -15 deg hits the ground at 75 deg incidence, -3 deg at 87 deg: cos ratio about 5.
  EXPECT_GT(steep / n_steep, 3.0 * shallow / n_shallow);
  const float expected =
      255.0F * defaultReflectivity()[0] * static_cast<float>(std::sin(degToRad(15.0)));
  EXPECT_NEAR(steep / n_steep, expected, 0.05 * expected);
}

TEST(LidarSimulator, RejectsBadConfiguration) {
  const World world = test::makeFlatWorld();
  const PortScene scene(world);
  VehicleRig rig;
  LidarParams params;
  params.rate_hz = 0.0;
  EXPECT_THROW(LidarSimulator(scene, rig, params), std::invalid_argument);
  rig.heads[1].T_lidar_head.translation() = Eigen::Vector3d(0.0, 0.0, 0.0);  // inside the body
  EXPECT_THROW(LidarSimulator(scene, rig), std::invalid_argument);
}

}  // namespace
}  // namespace duloc::sim
