// Scan-to-map refinement: a sweep displaced by a known rigid error is pulled back onto the
// planes of the survey; without enough planes the INS pose is kept.
#include <gtest/gtest.h>

#include "duloc/mapbuild/scan_refiner.hpp"
#include "synthetic_scene.hpp"

namespace duloc::mapbuild {
namespace {

testing::Scene structuredScene() {
  testing::Scene scene;
  scene.boxes.push_back({{-40.0F, 12.0F, 0.0F}, {40.0F, 13.0F, 5.0F}, 1});
  scene.boxes.push_back({{-40.0F, -13.0F, 0.0F}, {40.0F, -12.0F, 3.0F}, 2});
  scene.boxes.push_back({{25.0F, -12.0F, 0.0F}, {26.0F, 12.0F, 4.0F}, 3});
  scene.boxes.push_back({{-6.0F, 4.0F, 0.0F}, {-3.0F, 7.0F, 2.6F}, 4});
  scene.boxes.push_back({{8.0F, -8.0F, 0.0F}, {10.0F, -5.0F, 2.6F}, 5});
  return scene;
}

DeskewedSweep transformed(const DeskewedSweep& sweep, const Eigen::Isometry3d& T) {
  DeskewedSweep out = sweep;
  const Eigen::Isometry3f Tf = T.cast<float>();
  for (Eigen::Vector3f& p : out.p_map) p = Tf * p;
  for (Eigen::Vector3f& o : out.origin_map) o = Tf * o;
  return out;
}

TEST(ScanRefiner, PullsADisplacedSweepBackOntoTheSurveyPlanes) {
  const testing::Scene scene = structuredScene();
  testing::ScanPattern pattern;
  pattern.azimuth_steps = 1800;
  RefineParams params;
  params.point_stride = 2;
  ScanRefiner refiner(params);
  for (int k = 0; k < 20; ++k) {
    refiner.addToMap(testing::scan(
        scene, Eigen::Vector3f(-15.0F + 1.5F * static_cast<float>(k), 0.0F, 1.9F), pattern));
  }
  const DeskewedSweep truth = testing::scan(scene, Eigen::Vector3f(0.7F, 0.3F, 1.9F), pattern);
  Eigen::Isometry3d T_error = Eigen::Isometry3d::Identity();
  T_error.translation() = Eigen::Vector3d(0.03, -0.025, 0.02);
  T_error.linear() = (Eigen::AngleAxisd(0.1 * kRadPerDeg, Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(0.05 * kRadPerDeg, Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
  // The error acts about the sensor, as an INS pose error does.
  const Eigen::Vector3d sensor(0.7, 0.3, 1.9);
  const Eigen::Isometry3d T_about_sensor =
      Eigen::Translation3d(sensor) * T_error * Eigen::Translation3d(-sensor);
  const RefineResult result = refiner.align(transformed(truth, T_about_sensor));
  EXPECT_GT(result.correspondences, 1000u);
  const Eigen::Isometry3d residual = result.T_correction * T_about_sensor;
  const Eigen::Vector3d residual_at_sensor = residual * sensor - sensor;
  EXPECT_LT(residual_at_sensor.norm(), 0.005) << residual_at_sensor.transpose();
  EXPECT_LT(Eigen::AngleAxisd(residual.linear()).angle(), 0.02 * kRadPerDeg);
  EXPECT_THROW(refiner.addToMap(truth), std::logic_error);
}

TEST(ScanRefiner, KeepsTheInsPoseWithoutEnoughPlanes) {
  ScanRefiner refiner;
  testing::Scene empty;
  empty.ground_z = -100.0F;  // nothing within range
  testing::Scene scene = structuredScene();
  refiner.addToMap(testing::scan(scene, Eigen::Vector3f(0.0F, 0.0F, 1.9F), testing::ScanPattern{}));
  DeskewedSweep far_away =
      testing::scan(scene, Eigen::Vector3f(0.0F, 0.0F, 1.9F), testing::ScanPattern{});
  for (Eigen::Vector3f& p : far_away.p_map) p += Eigen::Vector3f(500.0F, 0.0F, 0.0F);
  const RefineResult result = refiner.align(far_away);
  EXPECT_TRUE(result.T_correction.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(result.correspondences, 0u);
}

}  // namespace
}  // namespace duloc::mapbuild
