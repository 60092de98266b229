// Two VLP-16 heads ray cast into a PortScene: per revolution one motion-distorted LidarSweep per
// head in that head's own frame (as its driver publishes it), with per-point time, ring, intensity
// and object id.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "duloc/common/sensor_data.hpp"
#include "duloc/sim/vehicle_rig.hpp"
#include "duloc/sim/world/lidar_error_model.hpp"
#include "duloc/sim/world/port_scene.hpp"
#include "duloc/sim/world/vlp16.hpp"

namespace duloc::sim {

/// T_map_body at `t_s` seconds (the caller's time base).
using PoseAtTime = std::function<Eigen::Isometry3d(double t_s)>;

/// Frame of head `head` (0: front left, 1: rear right), as bag/vehicle_topics.hpp names it.
inline constexpr std::array<const char*, 2> kHeadFrames{{"lidar_front_left", "lidar_rear_right"}};

/// The `lidar` realism source: the error model and each head's drawn per-laser offsets.
struct LidarRealism {
  LidarErrorModel model;
  std::array<HeadLaserCalibration, 2> lasers{};  ///< per head (0 front left, 1 rear right)
};

struct LidarParams {
  double rate_hz = 10.0;                           ///< rotation rate, one sweep per turn [Hz]
  std::array<bool, 2> head_enabled{{true, true}};  ///< false: that head is dead (no points)
  std::uint64_t noise_seed = 1;                    ///< range noise, mixed with each sweep stamp
  double self_mask_margin = 0.05;                  ///< body box inflation for the self-hit mask [m]
  Reflectivity reflectivity = defaultReflectivity();  ///< per ObjectKind, 0..1
  /// nullopt: the ideal VLP-16 (datasheet angles, Gaussian range noise rig.lidar.range_sigma).
  /// Set: rays leave at the true per-laser angles while points use the datasheet's, ranges carry
  /// the laser's offset, Eq. L1 noise, mixed pixels and dropouts (lidar_error_model.hpp).
  std::optional<LidarRealism> realism;
};

class LidarSimulator {
 public:
  /// The scene must outlive the simulator. Throws std::invalid_argument if the rate is not
  /// positive or a head sits inside the body box.
  LidarSimulator(const PortScene& scene, const VehicleRig& rig, const LidarParams& params = {});

  /// One revolution starting at `sweep_stamp` (the same instant is `sweep_start_s` in the time
  /// base of `T_map_body_at`): one sweep per enabled head, in head order, each in its own head
  /// frame (kHeadFrames; points d_head * range) with rings 0..15. The pose is evaluated once per
  /// firing cycle; every ray leaves the head at that pose and its point is expressed in the head
  /// frame of that same instant. Each sweep's stamp is its own first point (point times are
  /// relative to it, in [0, 1/rate)); an empty sweep keeps `sweep_stamp`. Points are in time
  /// order. The heads' clocks are ideal (the caller's). Not thread-safe (reuses buffers); the
  /// scene must be committed.
  std::vector<LidarSweep> scan(StampNs sweep_stamp, double sweep_start_s,
                               const PoseAtTime& T_map_body_at);

  /// The instance of the vehicle carrying this LiDAR (when fleet vehicles are instances too): its
  /// hits are ignored, so it need not be disabled and committed around each scan. nullopt: none.
  void setOwnInstance(std::optional<InstanceId> instance);

  const VehicleRig& rig() const { return rig_; }
  int firingsPerSweep() const { return firings_; }
  /// Rays cast per sweep: enabled heads x 16 x firings, less the self-masked ones.
  std::size_t raysPerSweep() const;
  std::size_t selfMaskedRays() const;

 private:
  /// Structure-of-arrays x, y, z, so packet set-up vectorises.
  struct Vectors {
    std::vector<float> x, y, z;
    void resize(std::size_t n) {
      x.resize(n);
      y.resize(n);
      z.resize(n);
    }
  };
  /// Per-firing table index of (head, laser, firing); firings padded to whole packets.
  std::size_t tableIndex(int head, int laser, int firing) const {
    return (static_cast<std::size_t>(head) * vlp16::kLasers + static_cast<std::size_t>(laser)) *
               padded_firings_ +
           static_cast<std::size_t>(firing);
  }
  /// Output slot of a ray, in time order (firing, laser, head).
  std::size_t slotIndex(int head, int laser, int firing) const {
    return (static_cast<std::size_t>(firing) * vlp16::kLasers + static_cast<std::size_t>(laser)) *
               2 +
           static_cast<std::size_t>(head);
  }
  void posesForSweep(double sweep_start_s, const PoseAtTime& T_map_body_at);
  void traceHead(int head, std::uint64_t sweep_seed);
  void fillDirections(int head, const Eigen::Isometry3d& T_lidar_head);
  /// The measured range of ray `i` of a packet whose true ranges are `ranges` (infinite: no
  /// hit), or a negative value for a dropout (realism only).
  float realisticRange(const float* ranges, int i, float cos_incidence, float reflectivity,
                       const LaserCalibration& laser, std::uint64_t& state) const;
  LidarSweep compact(int head, StampNs sweep_stamp) const;

  const PortScene& scene_;
  VehicleRig rig_;
  LidarParams params_;
  int firings_ = 0;
  std::size_t padded_firings_ = 0;
  unsigned own_instance_ = RTC_INVALID_GEOMETRY_ID;  ///< Embree instID of the own vehicle
  std::array<Eigen::Vector3f, 2> p_lidar_head_{};
  Vectors d_lidar_;  ///< per (head, laser, firing): unit beam direction in `lidar`
  Vectors d_head_;   ///< the same in its head's frame
  std::vector<int>
      valid_template_;  ///< per (head, laser, firing): -1 cast, 0 self-masked or padding
  // Per-sweep scratch, reused between sweeps.
  std::array<std::vector<float>, 9> R_map_body_;  ///< per firing, row-major entries of R_map_body
  std::array<Vectors, 2> origin_map_;             ///< per head and firing: ray origin in `map`
  std::vector<LidarPoint> slot_points_;           ///< per output slot
  std::vector<std::uint32_t> slot_ids_;
  std::vector<std::uint8_t> slot_valid_;
};

}  // namespace duloc::sim
