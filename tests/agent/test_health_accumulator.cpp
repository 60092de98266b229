// The 1 Hz health report built from per-sweep events.
#include <gtest/gtest.h>

#include "duloc/agent/health_accumulator.hpp"

namespace duloc::agent {
namespace {

core::SweepReport sweepReport(int prior_matches, int prior_inliers, double eig) {
  core::SweepReport report;
  report.used = true;
  report.update.matches[0] = prior_matches;
  report.update.inliers[0] = prior_inliers;
  report.update.matches[1] = 100;
  report.update.inliers[1] = 90;
  report.update.residual_rms[0] = 0.05;
  report.update.iterations = 3;
  report.update.min_position_information = eig;
  return report;
}

TEST(HealthAccumulator, AveragesTheSweepsOfTheIntervalAndStartsAnew) {
  HealthAccumulator acc("IGV07", msg::MODE_DUAL);
  SweepHealth health;
  health.frame_ms = 10.0;
  health.position_sigma_m = 0.1;
  acc.onSweep(sweepReport(400, 300, 900.0), health);
  health.frame_ms = 30.0;
  health.position_sigma_m = 0.3;
  acc.onSweep(sweepReport(600, 600, 500.0), health);
  health.frame_ms = 20.0;
  acc.onSweep(sweepReport(500, 250, 700.0), health);
  core::SweepReport skipped;  // not used: ignored
  acc.onSweep(skipped, health);
  const msg::VehicleHealth h =
      acc.report(fromSeconds(1.0), {core::HealthState::kTracking, ""}, {99.0, 9.5});
  EXPECT_EQ(h.vehicle_id(), "IGV07");
  EXPECT_EQ(h.seq(), 1u);
  EXPECT_EQ(h.sweeps(), 3u);
  EXPECT_DOUBLE_EQ(h.prior_matches(), 500.0);
  EXPECT_NEAR(h.prior_inlier_ratio(), (0.75 + 1.0 + 0.5) / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(h.degeneracy_min_eig(), 500.0);
  EXPECT_DOUBLE_EQ(h.frame_ms_median(), 20.0);
  EXPECT_DOUBLE_EQ(h.frame_ms_max(), 30.0);
  EXPECT_EQ(h.state(), msg::HEALTH_TRACKING);
  EXPECT_DOUBLE_EQ(h.imu_rate_hz(), 99.0);
  EXPECT_DOUBLE_EQ(h.lidar_rate_hz(), 9.5);
  const msg::VehicleHealth next = acc.report(fromSeconds(2.0), {core::HealthState::kLost, "x"}, {});
  EXPECT_EQ(next.seq(), 2u);
  EXPECT_EQ(next.sweeps(), 0u);
  EXPECT_EQ(next.state(), msg::HEALTH_LOST);
  EXPECT_EQ(next.reason(), "x");
}

TEST(HealthAccumulator, PoseJumpsAreStepsBeyondConstantVelocity) {
  HealthAccumulator acc("IGV01", msg::MODE_DUAL);
  for (int i = 0; i < 10; ++i) acc.onPose(i, Eigen::Vector3d(0.05 * i, 0, 0), false);
  acc.onPose(10, Eigen::Vector3d(0.5 + 0.3, 0, 0), true);  // 0.3 m beyond the prediction
  const msg::VehicleHealth h = acc.report(1, {}, {});
  EXPECT_NEAR(h.max_pose_jump_m(), 0.3, 1e-9);
  EXPECT_EQ(h.cv_poses(), 1u);
}

TEST(HealthAccumulator, ChangeEvidenceGoesToTheSubCellsOfTheManifestTiles) {
  HealthAccumulator acc("IGV01", msg::MODE_DUAL);  // 10 m evidence cells
  TileUsage usage;
  usage.manifest_version = 4;
  usage.tile_size_m = 50.0;
  msg::TileInUse tile;
  tile.tile_id("t_+0000_-0001");
  tile.version(2);
  usage.tiles.push_back(tile);
  acc.setTiles(usage);
  core::SweepReport a = sweepReport(500, 400, 100.0);
  a.change_evidence[{0, -1}] = {120, 30,
                                25};  // x 0..10 m, y -10..0 m: sub-cell (0, 4) of t_+0000_-0001
  a.change_evidence[{4, -5}] = {10, 2, 0};  // x 40..50 m, y -50..-40 m: sub-cell (4, 0)
  a.change_evidence[{-2, 3}] = {10, 0, 0};  // x -20..-10 m, y 30..40 m: t_-0001_+0000
  core::SweepReport b = a;
  b.change_evidence[{0, -1}] = {80, 10, 5};
  acc.onSweep(a, {});
  acc.onSweep(b, {});
  const msg::VehicleHealth h = acc.report(1, {}, {});
  EXPECT_EQ(h.manifest_version(), 4u);
  ASSERT_EQ(h.tiles_in_use().size(), 1u);
  EXPECT_EQ(h.tiles_in_use()[0].version(), 2u);
  ASSERT_EQ(h.change_evidence().size(), 2u);
  EXPECT_EQ(h.change_evidence()[0].tile_id(), "t_+0000_-0001");
  EXPECT_EQ(h.change_evidence()[0].points(), 220u);
  EXPECT_EQ(h.change_evidence()[0].unexplained(),
            30u);  // the unoccupied count, not the plane count
  EXPECT_DOUBLE_EQ(h.change_evidence()[0].cell_m(), 10.0);
  const auto& cells = h.change_evidence()[0].cells();
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0].ix(), 0);
  EXPECT_EQ(cells[0].iy(), 4);
  EXPECT_EQ(cells[0].points(), 200u);
  EXPECT_EQ(cells[0].unexplained(), 30u);
  EXPECT_EQ(cells[1].ix(), 4);
  EXPECT_EQ(cells[1].iy(), 0);
  EXPECT_EQ(h.change_evidence()[1].tile_id(), "t_-0001_+0000");
  // A 25 m evidence grid on 50 m tiles: four sub-cells per tile.
  const auto merged =
      tileEvidence({{{0, 0}, {5, 1, 1}}, {{1, 1}, {7, 2, 2}}, {{2, 0}, {1, 1, 1}}}, 25.0, 50.0);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0].tile_id(), "t_+0000_+0000");
  EXPECT_EQ(merged[0].points(), 12u);
  ASSERT_EQ(merged[0].cells().size(), 2u);
  EXPECT_EQ(merged[0].cells()[1].ix(), 1);
  EXPECT_EQ(merged[0].cells()[1].iy(), 1);
  EXPECT_EQ(merged[1].tile_id(), "t_+0001_+0000");
  EXPECT_EQ(merged[1].cells()[0].ix(), 0);
}

}  // namespace
}  // namespace duloc::agent
