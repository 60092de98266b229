// HeadFusion: known mounts and clock offsets give the expected fused points, rings and times;
// arrival order does not matter; a dead head does not stall the stream; unknown frames fail.
#include <gtest/gtest.h>

#include <stdexcept>

#include "duloc/core/head_fusion.hpp"

namespace duloc::core {
namespace {

constexpr StampNs kT0 = 1'000'000'000'000LL;

VehicleCalibration twoHeads() {
  VehicleCalibration calibration;
  LidarHeadCalibration front;
  front.name = "front_left";
  front.frame_id = "lidar_front_left";
  front.T_base_head = Eigen::Isometry3d(Eigen::Translation3d(7.0, 1.0, 1.0));
  front.time_offset_s = 0.002;  // its stamps run 2 ms ahead of the IMU clock
  LidarHeadCalibration rear;
  rear.name = "rear_right";
  rear.frame_id = "lidar_rear_right";
  rear.T_base_head = Eigen::Isometry3d(Eigen::Translation3d(-7.0, -1.0, 1.0) *
                                       Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  rear.time_offset_s = -0.001;
  calibration.heads = {front, rear};
  return calibration;
}

/// A head sweep of two points: (1, 0, 0) ring 3 at 0 s and (2, 0, 0) ring 5 at 0.09 s.
LidarSweep headSweep(const std::string& frame, StampNs stamp) {
  LidarSweep sweep;
  sweep.frame_id = frame;
  sweep.stamp = stamp;
  LidarPoint a;
  a.x = 1.0F;
  a.ring = 3;
  LidarPoint b;
  b.x = 2.0F;
  b.ring = 5;
  b.time = 0.09F;
  sweep.points = {a, b};
  return sweep;
}

TEST(HeadFusion, TwoHeadsGiveTheExpectedPointsAndTimes) {
  HeadFusion fusion(twoHeads());
  // Front stamped kT0 + 2 ms is kT0 on the IMU clock; rear stamped kT0 + 4 ms is kT0 + 5 ms.
  EXPECT_TRUE(fusion.add(headSweep("lidar_front_left", kT0 + 2'000'000)).empty());
  const std::vector<LidarSweep> out = fusion.add(headSweep("lidar_rear_right", kT0 + 4'000'000));
  ASSERT_EQ(out.size(), 1U);
  const LidarSweep& fused = out.front();
  EXPECT_EQ(fused.frame_id, "lidar");
  EXPECT_EQ(fused.stamp, kT0);
  ASSERT_EQ(fused.points.size(), 4U);
  // Time order: front 0, rear 0.005, front 0.09, rear 0.095.
  EXPECT_FLOAT_EQ(fused.points[0].time, 0.0F);
  EXPECT_FLOAT_EQ(fused.points[1].time, 0.005F);
  EXPECT_FLOAT_EQ(fused.points[2].time, 0.09F);
  EXPECT_FLOAT_EQ(fused.points[3].time, 0.095F);
  EXPECT_FLOAT_EQ(fused.points[0].x, 8.0F);  // front: (1, 0, 0) + (7, 1, 1)
  EXPECT_FLOAT_EQ(fused.points[0].y, 1.0F);
  EXPECT_FLOAT_EQ(fused.points[0].z, 1.0F);
  EXPECT_EQ(fused.points[0].ring, 3);
  EXPECT_NEAR(fused.points[1].x, -8.0F, 1e-5);  // rear: turned by pi, then (-7, -1, 1)
  EXPECT_NEAR(fused.points[1].y, -1.0F, 1e-5);
  EXPECT_EQ(fused.points[1].ring, 16 + 3) << "the rear head's rings follow the front head's 16";
  EXPECT_EQ(fused.points[3].ring, 16 + 5);
  EXPECT_NEAR(fused.points[3].x, -9.0F, 1e-5);
}

TEST(HeadFusion, ArrivalOrderDoesNotMatter) {
  HeadFusion in_order(twoHeads());
  HeadFusion reversed(twoHeads());
  std::vector<LidarSweep> a;
  std::vector<LidarSweep> b;
  for (int k = 0; k < 5; ++k) {
    const StampNs t = kT0 + k * 100'000'000LL;
    for (LidarSweep& s : in_order.add(headSweep("lidar_front_left", t + 2'000'000)))
      a.push_back(std::move(s));
    for (LidarSweep& s : in_order.add(headSweep("lidar_rear_right", t + 4'000'000)))
      a.push_back(std::move(s));
    for (LidarSweep& s : reversed.add(headSweep("lidar_rear_right", t + 4'000'000)))
      b.push_back(std::move(s));
    for (LidarSweep& s : reversed.add(headSweep("lidar_front_left", t + 2'000'000)))
      b.push_back(std::move(s));
  }
  ASSERT_EQ(a.size(), 5U);
  ASSERT_EQ(b.size(), 5U);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].stamp, kT0 + static_cast<StampNs>(k) * 100'000'000LL);
    EXPECT_EQ(b[k].stamp, a[k].stamp);
    ASSERT_EQ(b[k].points.size(), 4U);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(b[k].points[i].x, a[k].points[i].x);
      EXPECT_EQ(b[k].points[i].ring, a[k].points[i].ring);
      EXPECT_EQ(b[k].points[i].time, a[k].points[i].time);
    }
  }
}

TEST(HeadFusion, ADeadHeadDoesNotStallTheStream) {
  HeadFusion fusion(twoHeads());
  std::vector<LidarSweep> out;
  for (int k = 0; k < 4; ++k) {
    for (LidarSweep& s :
         fusion.add(headSweep("lidar_front_left", kT0 + k * 100'000'000LL + 2'000'000))) {
      out.push_back(std::move(s));
    }
  }
  // Each sweep is out once the head's next one comes; the last waits for the end of the stream.
  ASSERT_EQ(out.size(), 3U);
  for (std::size_t k = 0; k < out.size(); ++k) {
    EXPECT_EQ(out[k].stamp, kT0 + static_cast<StampNs>(k) * 100'000'000LL);
    ASSERT_EQ(out[k].points.size(), 2U);
    EXPECT_LT(out[k].points[1].ring, 16);
  }
  EXPECT_EQ(fusion.flush().size(), 1U);
  EXPECT_TRUE(fusion.flush().empty());
}

TEST(HeadFusion, ALateHeadIsLeftOutAfterTheWait) {
  HeadFusionParams params;
  params.max_wait_s = 0.05;
  HeadFusion fusion(twoHeads(), params);
  EXPECT_TRUE(fusion.add(headSweep("lidar_front_left", kT0 + 2'000'000)).empty());
  // The rear head's sweep of the next revolution ends 0.19 s after the first one's end.
  const std::vector<LidarSweep> out =
      fusion.add(headSweep("lidar_rear_right", kT0 + 104'000'000 + 100'000'000));
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].points.size(), 2U);
  // A rear sweep starting before the fused stamp, arriving now, is too late.
  EXPECT_TRUE(fusion.add(headSweep("lidar_rear_right", kT0 - 10'000'000)).empty());
  EXPECT_EQ(fusion.lateSweeps(), 1U);
}

TEST(HeadFusion, UnknownFrameIsRejectedByName) {
  HeadFusion fusion(twoHeads());
  try {
    fusion.add(headSweep("lidar_roof", kT0));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'lidar_roof'"), std::string::npos) << e.what();
  }
}

TEST(HeadFusion, AFusedSweepPassesThroughUnchanged) {
  HeadFusion fusion(twoHeads());
  LidarSweep fused = headSweep("lidar", kT0);
  fused.points[1].ring = 30;
  const std::vector<LidarSweep> out = fusion.add(fused);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0].stamp, kT0);
  EXPECT_EQ(out[0].points[1].ring, 30);
  EXPECT_EQ(out[0].points[1].x, 2.0F);
}

}  // namespace
}  // namespace duloc::core
