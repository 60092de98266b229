// Each LiDAR head publishes its own sweep in its own frame and clock; the estimator takes one
// sweep per period in `lidar` (= `base`) on the IMU's clock. HeadFusion pairs the heads' sweeps of
// one revolution (their spans on the IMU clock overlap) and fuses them:
//   p_base = T_base_head * p_head,   t_imu = head stamp - time_offset + point time,
// the fused stamp is the earliest point and head h's rings follow the earlier heads' rings, so
// the estimator's per-ring logic keeps working. A dead or late head does not stall the stream.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "duloc/common/sensor_data.hpp"
#include "duloc/common/vehicle_calibration.hpp"

namespace duloc::core {

struct HeadFusionParams {
  /// [s] of sensor time (the newest sweep end seen) a partial revolution waits for its missing
  /// heads past its own end, before it is emitted without them.
  double max_wait_s = 0.15;
  std::string fused_frame =
      kFusedLidarFrame;  ///< frame of the fused sweeps (and of sweeps passed through)
};

class HeadFusion {
 public:
  /// One head per calibration head, in its ring order. Throws std::invalid_argument naming the
  /// frame if two heads share a frame.
  explicit HeadFusion(const VehicleCalibration& calibration, HeadFusionParams params = {});

  /// Takes one sweep (any head, any order of arrival) and returns the fused sweeps it completes,
  /// oldest first: a revolution is emitted when every head is in it, when one of its heads
  /// delivers its next sweep, or when max_wait_s of sensor time has passed since its end. A
  /// sweep already in `fused_frame` is returned unchanged (after anything pending). Throws
  /// std::invalid_argument naming the frame of a sweep from no known head.
  std::vector<LidarSweep> add(LidarSweep sweep);
  /// Everything still pending (end of the stream).
  std::vector<LidarSweep> flush();

  /// Head sweeps dropped because they start before the last fused stamp (too late: fusing them
  /// would send the estimator back in time). A late sweep after that stamp comes out alone.
  std::size_t lateSweeps() const { return late_; }

 private:
  /// A head's sweep on the IMU clock, its points still in the head frame.
  struct HeadSweep {
    std::size_t head = 0;
    StampNs start = 0;  ///< first point, IMU clock
    StampNs end = 0;    ///< last point, IMU clock
    LidarSweep sweep;
  };
  /// Head sweeps of one revolution, at most one per head.
  struct Revolution {
    std::vector<HeadSweep> heads;
    StampNs start = 0;
    StampNs end = 0;
    bool has(std::size_t head) const;
  };

  std::size_t headOf(const std::string& frame_id) const;
  HeadSweep onImuClock(std::size_t head, LidarSweep sweep) const;
  void place(HeadSweep sweep, std::vector<LidarSweep>& out);
  void emitReady(StampNs newest_end, std::vector<LidarSweep>& out);
  void emitFront(std::vector<LidarSweep>& out);
  LidarSweep fuse(Revolution revolution) const;

  VehicleCalibration calibration_;
  HeadFusionParams params_;
  std::vector<std::uint16_t> ring_offsets_;  ///< per head: rings of the earlier heads
  std::deque<Revolution> pending_;           ///< by start
  StampNs emitted_start_ = 0;                ///< stamp of the last emitted revolution
  bool emitted_any_ = false;
  std::size_t late_ = 0;
};

}  // namespace duloc::core
